// ReproductionPlan: every figure of docs/model.md "What the paper reports" (items
// 1-6 and Figure 4's five curves, also with r = 0.05 m and M0 = 100 N m) as a
// list of cases to run under both presets, and the rows that compare the
// paper's printed values with what the runs measured, with the agreement
// docs/model.md states. Knows no solver and no protobuf: whoever runs the cases
// (the local tool with the solver, the C++ client through a server) hands back
// one RunMeasures per case.
//
// Thread safety: a plan is immutable after construction.
#pragma once

#include <string>
#include <vector>

namespace swingplate::paper {

inline constexpr int kPresets = 2;  // index 0: paper_reproduction, 1: as_printed
// "paper_reproduction" or "as_printed".
const char* PresetName(int index);

// One scenario of the paper's section 4 (D is the damping factor).
struct Case {
  int preset = 0;
  double stiffness = 5e8, delta_l = 0.0, delta_b = 0.0, damping = 0.1, friction_radius = 0.025,
         friction_torque = 0.0;
};

// What the rows need from one run (units as in swingplate.v1.Summary).
struct RunMeasures {
  std::string status =
      "ok";  // ok, friction_locking, non_convergence, invalid, cancelled, time_limit
  double tau_last_step_s = 0, phi1_tau_deg = 0, delta_phi1_percent = 0, max_phi1_dot_rad_s = 0;
  // The member force N2 (reading 4) and its statistics over the semicycle.
  double n2_oscillation_end_phi1_deg = 0, n2_oscillation_end_time_s = 0, n2_rise_start_n = 0,
         n2_maximum_n = 0, n2_end_value_n = 0, n2_max_mean_n = 0, n2_amplitude_at_max_mean_n = 0,
         n2_end_mean_n = 0, n2_end_amplitude_n = 0;
  double n2_min_n = 0, n2_max_n = 0, n2_last_n = 0;
};

// One printed figure.
struct FigureRow {
  std::string item;       // "1", "3", "4", ...
  std::string quantity;   // "phi1(tau)", "N2 maximum", ...
  std::string condition;  // "c = 5e8, Dl = +0.1 mm, D = 0.1"
  std::string unit;
  double paper = 0.0;
  double tolerance = 0.0;  // docs/model.md's stated agreement (0: not a check)
  double computed[kPresets] = {0.0, 0.0};
  std::string note;  // explanation of a known discrepancy, if any
  bool Within(int preset) const;
};

// One curve of Figure 4 (Delta phi1 against c1 = c2 = c3, D = 0.1).
struct Figure4Curve {
  std::string label;  // "curve 1 (Dl = 0, Db = 0)"
  double delta_l = 0.0, delta_b = 0.0, friction_radius = 0.025, friction_torque = 0.0;
  std::vector<double> stiffness;              // [N/m]
  std::vector<double> delta_phi1[kPresets];   // [%]
  std::vector<std::string> status[kPresets];  // locking where the plate stops early
};

struct Reproduction {
  std::vector<FigureRow> rows;
  // Figure 4 (r = 0.025, M0 = 0), then the same curves with r = 0.05 (item 5)
  // and with M0 = 100 N m (item 6).
  std::vector<Figure4Curve> figure4, figure4_r050, figure4_m0_100;
  double wall_seconds = 0.0;
  long scenarios = 0;
};

// `points` values from 5e7 to 6.5e8 N/m.
std::vector<double> StiffnessGrid(int points);

class ReproductionPlan {
 public:
  // `stiffness_points` values of c per Figure 4 curve.
  explicit ReproductionPlan(int stiffness_points);

  // Run these; hand their measures, in this order, to Evaluate.
  const std::vector<Case>& cases() const { return cases_; }
  Reproduction Evaluate(const std::vector<RunMeasures>& results) const;

 private:
  // Adds the case for both presets; returns the index of the first.
  size_t Add(double c, double dl, double db, double d = 0.1, double r = 0.025, double m0 = 0.0);

  std::vector<double> grid_;
  std::vector<Case> cases_;
  std::vector<std::vector<size_t>> curve_ids_[3];  // [family][curve][stiffness]
  size_t item1_ = 0, item1_db_ = 0, item3_[5] = {};
};

}  // namespace swingplate::paper
