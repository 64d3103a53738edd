// PaperFigures: every figure of MODEL.md "What the paper reports" (items 1-6
// and Figure 4's five curves) recomputed under both presets, side by side with
// the paper's value, the difference and the agreement MODEL.md states.
//
// Thread safety: ComputeReproduction is reentrant; it runs its scenarios on
// `threads` worker threads of its own.
#pragma once

#include <string>
#include <vector>

#include "solver/scenario.h"
#include "solver/summary.h"

namespace swingplate::reproduction {

inline constexpr int kPresets = 2;  // index 0: paper_reproduction, 1: as_printed
Preset PresetAt(int index);

// One printed figure.
struct FigureRow {
  std::string item;       // "1", "3", "4", ...
  std::string quantity;   // "phi1(tau)", "N2 maximum", ...
  std::string condition;  // "c = 5e8, Dl = +0.1 mm, D = 0.1"
  std::string unit;
  double paper = 0.0;
  double tolerance = 0.0;  // MODEL.md's stated agreement (0: not a check)
  double computed[kPresets] = {0.0, 0.0};
  std::string note;        // explanation of a known discrepancy, if any
  bool Within(int preset) const;
};

// One curve of Figure 4 (Delta phi1 against c1 = c2 = c3, D = 0.1).
struct Figure4Curve {
  std::string label;  // "curve 1 (Dl = 0, Db = 0)"
  double delta_l = 0.0, delta_b = 0.0, friction_radius = 0.025, friction_torque = 0.0;
  std::vector<double> stiffness;                 // [N/m]
  std::vector<double> delta_phi1[kPresets];      // [%]
  std::vector<RunStatus> status[kPresets];       // locking where the plate stops early
};

struct Reproduction {
  std::vector<FigureRow> rows;
  // Figure 4 (r = 0.025, M0 = 0), then the same curves with r = 0.05 (item 5)
  // and with M0 = 100 N m (item 6).
  std::vector<Figure4Curve> figure4, figure4_r050, figure4_m0_100;
  double wall_seconds = 0.0;
  long scenarios = 0;
};

// The Figure 4 stiffness grid: `points` values from 5e7 to 6.5e8 N/m.
std::vector<double> StiffnessGrid(int points);

// The paper's section 4 scenario for a preset.
Scenario PaperScenario(Preset preset, double stiffness, double delta_l, double delta_b, double damping = 0.1,
                       double friction_radius = 0.025, double friction_torque = 0.0);

Reproduction ComputeReproduction(int stiffness_points, int threads);

}  // namespace swingplate::reproduction
