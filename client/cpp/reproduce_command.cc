#include "reproduce_command.h"

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "paper/reproduction_report.h"
#include "paper_figures.h"
#include "progress_bar.h"
#include "sweep_runner.h"

namespace swingplate::cli {
namespace {

CliStatus WriteFile(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path);
  out << text;
  out.close();
  if (!out) return InputError("cannot write " + Quote(path.string()));
  return Success();
}

}  // namespace

CliStatus ReproduceCommand(const ConnectionOptions& connection, const ReproduceOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  const paper::ReproductionPlan plan(options.points);
  v1::SweepSpec spec;
  for (const paper::Case& c : plan.cases()) *spec.add_scenarios() = ToScenario(c);
  auto channel = CreateChannel(connection);
  if (!channel.ok()) return channel.error();
  std::vector<paper::RunMeasures> measures(plan.cases().size());
  SweepRunOptions run;
  run.parallel_calls = options.parallel_calls;
  run.max_attempts = options.max_attempts;
  ProgressBar progress(std::cerr, IsTerminal(std::cerr), "reproduce");
  auto done = RunSweepInChunks(
      *channel, connection, spec, run,
      [&](const v1::PointResult& point) { measures[point.index()] = MeasuresOf(point.summary()); },
      [&](uint64_t count, uint64_t total) {
        if (!options.quiet) progress.Update(count, total);
      });
  progress.Finish();
  if (!done.ok()) return done.error();

  paper::Reproduction rep = plan.Evaluate(measures);
  rep.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cout << paper::ToText(rep, " (through the server)") << std::flush;
  if (options.out_dir.empty()) return Success();
  const std::filesystem::path out = options.out_dir;
  std::error_code ec;
  std::filesystem::create_directories(out, ec);
  for (const auto& [name, text] : {std::pair{"reproduction.json", paper::ToJson(rep)},
                                   std::pair{"reproduction.md", paper::ToMarkdown(rep)},
                                   std::pair{"figure4.csv", paper::Figure4Csv(rep)}}) {
    if (auto written = WriteFile(out / name, text); !written.ok()) return written.error();
  }
  std::cout << "wrote " << out.string() << "/{reproduction.json,reproduction.md,figure4.csv}\n";
  return Success();
}

}  // namespace swingplate::cli
