// Runs the paper's first semicycle (item 1: c = 5e8 N/m, D = 0.1, r = 0.025 m)
// through the installed solver and prints Delta phi1 [%]; exits 1 on a solver
// error. The test compares the figure with the paper's 21.92 %.
#include <cstdio>

#include "solver/simulation.h"

int main() {
  swingplate::Scenario scenario;
  scenario.parameters = swingplate::PresetParameters(swingplate::Preset::kPaperReproduction);
  swingplate::Result<swingplate::Summary> summary = swingplate::Simulate(scenario);
  if (!summary.ok()) {
    std::fprintf(stderr, "%s\n", summary.status().message().c_str());
    return 1;
  }
  std::printf("delta_phi1_percent %.5f\n", summary->delta_phi1);
  return 0;
}
