// Paper figures: every figure of MODEL.md "What the paper reports" (items 1-6
// and Figure 4's five curves) as scenarios to run on a server, and the rows
// comparing the paper's values with the computed ones under both presets.
// It mirrors the local tool swingplate-reproduce (server/reproduction/) row
// for row, with the same conditions, tolerances and notes, but knows only the
// proto API: scenarios are swingplate.v1 messages, results v1::Summary.
//
// Thread safety: ReproductionPlan is immutable after construction.
#pragma once

#include <string>
#include <vector>

#include "swingplate/v1/scenario.pb.h"

namespace swingplate::cli {

inline constexpr int kPresets = 2;  // index 0: paper_reproduction, 1: as_printed
const char* PresetName(int index);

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
  std::vector<v1::RunStatus> status[kPresets];   // locking where the plate stops early
};

struct Reproduction {
  std::vector<FigureRow> rows;
  // Figure 4 (r = 0.025, M0 = 0), then the same curves with r = 0.05 (item 5)
  // and with M0 = 100 N m (item 6).
  std::vector<Figure4Curve> figure4, figure4_r050, figure4_m0_100;
  double wall_seconds = 0.0;
  long scenarios = 0;
};

class ReproductionPlan {
 public:
  // `stiffness_points` values of c from 5e7 to 6.5e8 N/m per Figure 4 curve.
  explicit ReproductionPlan(int stiffness_points);

  // Run these (each for both presets, adjacent); pass their summaries, in this
  // order, to Evaluate.
  const std::vector<v1::Scenario>& scenarios() const { return scenarios_; }
  Reproduction Evaluate(const std::vector<v1::Summary>& summaries) const;

 private:
  // Adds the scenario for both presets; returns the index of the first.
  size_t Add(double c, double dl, double db, double d = 0.1, double r = 0.025, double m0 = 0.0);

  std::vector<double> grid_;
  std::vector<v1::Scenario> scenarios_;
  std::vector<std::vector<size_t>> curve_ids_[3];  // [family][curve][stiffness]
  size_t item1_ = 0, item1_db_ = 0, item3_[5] = {};
};

// The paper's section 4 scenario for a preset (by name).
v1::Scenario PaperScenario(const std::string& preset, double stiffness, double delta_l, double delta_b,
                           double damping = 0.1, double friction_radius = 0.025, double friction_torque = 0.0);

}  // namespace swingplate::cli
