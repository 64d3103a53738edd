// swingplate-reproduce: recomputes every figure of docs/model.md "What the paper
// reports" under both presets, prints paper vs computed, writes
// reproduction.json, reproduction.md, figure4.csv and figure4.png into --out.
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

#include "paper/reproduction_report.h"
#include "reproduction/paper_figures.h"

namespace {

constexpr const char* kUsage =
    "usage: swingplate-reproduce [--out DIR] [--points N] [--threads N] [--no-plot]\n"
    "  --out DIR     output folder (default: reproduction)\n"
    "  --points N    stiffness values per Figure 4 curve, 5e7..6.5e8 N/m (default 25, >= 13 "
    "recommended)\n"
    "  --threads N   worker threads (default: all cores)\n"
    "  --no-plot     skip figure4.png (needs /usr/bin/python3 with matplotlib)\n";

bool WriteFile(const std::filesystem::path& path, const std::string& text) {
  std::ofstream f(path);
  f << text;
  return static_cast<bool>(f);
}

std::filesystem::path PlotScript() {
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  for (const std::filesystem::path& p :
       {exe.parent_path() / "plot_figure4.py",
        exe.parent_path() / "../share/swingplate/plot_figure4.py"}) {
    if (std::filesystem::exists(p)) return p;
  }
  return {};
}

}  // namespace

int main(int argc, char** argv) {
  std::filesystem::path out = "reproduction";
  int points = 25;
  int threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  bool plot = true;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    const auto value = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "swingplate-reproduce: %s needs a value\n%s", arg.c_str(), kUsage);
        std::exit(2);
      }
      return argv[++i];
    };
    if (arg == "--out") {
      out = value();
    } else if (arg == "--points") {
      points = std::atoi(value().c_str());
    } else if (arg == "--threads") {
      threads = std::atoi(value().c_str());
    } else if (arg == "--no-plot") {
      plot = false;
    } else if (arg == "--help" || arg == "-h") {
      std::fputs(kUsage, stdout);
      return 0;
    } else {
      std::fprintf(stderr, "swingplate-reproduce: unknown argument %s\n%s", arg.c_str(), kUsage);
      return 2;
    }
  }
  if (points < 2 || points > 1000) {
    std::fprintf(stderr, "swingplate-reproduce: --points must be in 2..1000\n");
    return 2;
  }
  if (threads < 1 || threads > 256) {
    std::fprintf(stderr, "swingplate-reproduce: --threads must be in 1..256\n");
    return 2;
  }
  const swingplate::paper::Reproduction rep =
      swingplate::reproduction::ComputeReproduction(points, threads);
  std::fputs(swingplate::paper::ToText(rep).c_str(), stdout);

  std::error_code ec;
  std::filesystem::create_directories(out, ec);
  if (!WriteFile(out / "reproduction.json", swingplate::paper::ToJson(rep)) ||
      !WriteFile(out / "reproduction.md", swingplate::paper::ToMarkdown(rep)) ||
      !WriteFile(out / "figure4.csv", swingplate::paper::Figure4Csv(rep))) {
    std::fprintf(stderr, "swingplate-reproduce: cannot write into %s\n", out.c_str());
    return 1;
  }
  std::printf("wrote %s/{reproduction.json,reproduction.md,figure4.csv}\n", out.c_str());
  if (plot) {
    const std::filesystem::path script = PlotScript();
    if (script.empty()) {
      std::fprintf(stderr,
                   "swingplate-reproduce: plot_figure4.py not found; skipped figure4.png\n");
      return 1;
    }
    const std::string cmd = "/usr/bin/python3 '" + script.string() + "' '" +
                            (out / "figure4.csv").string() + "' '" +
                            (out / "figure4.png").string() + "'";
    if (std::system(cmd.c_str()) != 0) {
      std::fprintf(stderr,
                   "swingplate-reproduce: plotting failed (is python3-matplotlib installed?)\n");
      return 1;
    }
    std::printf("wrote %s/figure4.png\n", out.c_str());
  }
  return 0;
}
