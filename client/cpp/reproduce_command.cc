#include "reproduce_command.h"

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "paper_figures.h"
#include "progress_bar.h"
#include "reproduction_report.h"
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
  const ReproductionPlan plan(options.points);
  v1::SweepSpec spec;
  for (const auto& s : plan.scenarios()) *spec.add_scenarios() = s;
  auto channel = CreateChannel(connection);
  if (!channel.ok()) return channel.error();
  std::vector<v1::Summary> summaries(plan.scenarios().size());
  SweepRunOptions run;
  run.parallel_calls = options.parallel_calls;
  run.max_attempts = options.max_attempts;
  ProgressBar progress(std::cerr, IsTerminal(std::cerr), "reproduce");
  auto done = RunSweepInChunks(
      *channel, connection, spec, run, [&](const v1::PointResult& point) { summaries[point.index()] = point.summary(); },
      [&](uint64_t count, uint64_t total) {
        if (!options.quiet) progress.Update(count, total);
      });
  progress.Finish();
  if (!done.ok()) return done.error();

  Reproduction rep = plan.Evaluate(summaries);
  rep.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cout << ReproductionText(rep) << std::flush;
  if (options.out_dir.empty()) return Success();
  const std::filesystem::path out = options.out_dir;
  std::error_code ec;
  std::filesystem::create_directories(out, ec);
  for (const auto& [name, text] : {std::pair{"reproduction.json", ReproductionJson(rep)},
                                   std::pair{"reproduction.md", ReproductionMarkdown(rep)},
                                   std::pair{"figure4.csv", Figure4Csv(rep)}}) {
    if (auto written = WriteFile(out / name, text); !written.ok()) return written.error();
  }
  std::cout << "wrote " << out.string() << "/{reproduction.json,reproduction.md,figure4.csv}\n";
  return Success();
}

}  // namespace swingplate::cli
