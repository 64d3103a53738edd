#include "sweep_command.h"

#include <fstream>
#include <iostream>

#include "info_command.h"
#include "point_writers.h"
#include "progress_bar.h"
#include "sweep_plan.h"

namespace swingplate::cli {

CliStatus SweepCommand(const ConnectionOptions& connection, const SweepOptions& options) {
  auto spec = BuildSweepSpec(options.sweep);
  if (!spec.ok()) return spec.error();
  auto total = CountPoints(*spec);
  if (!total.ok()) return total.error();
  if (options.dry_run) {
    std::cout << ToJson(*spec, true) << "\n";
    std::cerr << *total << " points\n";
    return Success();
  }
  std::ofstream file;
  if (!options.output.empty()) {
    file.open(options.output);
    if (!file) return InputError("cannot write '" + options.output + "'");
  }
  std::ostream& out = options.output.empty() ? std::cout : file;
  PointWriterOptions writing{options.columns, {}};
  if (options.format == "csv") {
    auto units = ParameterUnits(connection);
    if (!units.ok()) return units.error();
    writing.units = std::move(*units);
  }
  auto writer = MakePointWriter(options.format, out, writing);
  if (!writer.ok()) return writer.error();
  auto ordered = InIndexOrder(std::move(*writer));

  auto channel = CreateChannel(connection);
  if (!channel.ok()) return channel.error();
  ProgressBar progress(std::cerr, IsTerminal(std::cerr), "sweep");
  auto done = RunSweepInChunks(
      *channel, connection, *spec, options.run,
      [&](const v1::PointResult& point) { ordered->Write(point); },
      [&](uint64_t count, uint64_t all) {
        if (!options.quiet) progress.Update(count, all);
      });
  progress.Finish();
  ordered->Finish();
  if (!done.ok()) return done.error();
  if (!options.output.empty()) {
    file.close();
    if (!file) return InputError("error writing '" + options.output + "'");
    if (!options.quiet) std::cerr << "wrote " << *done << " points to " << options.output << "\n";
  }
  return Success();
}

}  // namespace swingplate::cli
