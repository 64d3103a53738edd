#include "convert/parameter_specs.h"

#include <cmath>
#include <cstdio>
#include <limits>
#include <unordered_map>

#include "solver/parameters.h"

namespace swingplate::convert {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// The solver's magnitude bound, also on the fields as typed, so that
// plate.mass_kg = 1e300 is refused at its own field instead of surfacing as
// an infinite viscosity.
constexpr double kMaxMagnitude = kMaxParameterMagnitude;

// Range shorthands: the rules of ValidateScenario (server/solver) on one field.
struct Range {
  double min, max;
  bool min_exclusive, max_exclusive;
};
constexpr Range kAny{-kInf, kInf, false, false};
constexpr Range kPositive{0.0, kMaxMagnitude, true, false};
constexpr Range kNonNegative{0.0, kMaxMagnitude, false, false};
// D: far beyond critical damping at 1000, and beta = 2 D sqrt(3 c m4) / 3 then
// stays within the magnitude bound for the stiffnesses and masses of the paper.
constexpr Range kDampingFactor{0.0, 1000.0, false, false};
// Bounded above by a solver rule relative to another field instead (L1(0)
// within 10 % of l1, d_k <= l_k).
constexpr Range kPositiveRelative{0.0, kInf, true, false};
constexpr Range kNonNegativeRelative{0.0, kInf, false, false};
constexpr Range kBelowRightAngle{-90.0, 90.0, true, true};  // |angle| < 90 deg
constexpr Range kStep{0.0, 0.1, true, false};               // (0, 0.1] s
constexpr Range kStaticRatio{1.0, 100.0, false, false};     // mu_s / mu_d
// v_s: far beyond any swing's rate, and its default v_t = 1.5 v_s stays bounded.
constexpr Range kStictionVelocity{0.0, 1000.0, true, false};

std::vector<ParameterSpec> BuildSpecs() {
  std::vector<ParameterSpec> t;
  auto add = [&t](std::string path, std::string unit, Range r, std::string description) {
    t.push_back({std::move(path), std::move(unit), r.min, r.max, r.min_exclusive, r.max_exclusive,
                 false, std::move(description)});
  };
  auto add_integer = [&t](std::string path, double min, double max, std::string description) {
    t.push_back({std::move(path), "1", min, max, false, false, true, std::move(description)});
  };

  add("model.delta_l_m", "m", kAny,
      "Dl: link 2 is Dl longer than link2.length_m (l2 += Dl; l2 + Dl must stay > 0); paper: "
      "-1e-4, 0, 1e-4");
  add("model.delta_b_m", "m", kAny,
      "Db: the middle member moves by Db (b1 -= Db, b2 += Db; both must stay > 0); paper: 0 or "
      "0.5");
  add("model.stiffness_n_per_m", "N/m", kPositive,
      "c: stiffness of every member without its own link<k>.stiffness_n_per_m; paper range "
      "5e7..6.5e8");
  add("model.viscosity_n_s_per_m", "N s/m", kNonNegative,
      "beta: dashpot viscosity of every member without its own value; exclusive with "
      "model.damping_factor "
      "(the default comes from D = 0.1)");
  add("model.damping_factor", "1", kDampingFactor,
      "D: damping factor of every member without its own value, beta_k = 2 D sqrt(3 c_k m4) / 3; "
      "exclusive "
      "with model.viscosity_n_s_per_m; paper range 0.005..0.3");
  add("model.friction_radius_m", "m", kNonNegative,
      "r: friction radius of every hinge without its own value (eq 11); paper: 0.025 or 0.05");
  add("model.friction_torque_nm", "N m", kNonNegative,
      "M0: friction torque (prestress) of every hinge without its own value (eq 11); paper: 0 or "
      "100");
  add("model.gravity_m_s2", "m/s^2", kPositive, "g (9.81 fits the paper better than 9.80665)");

  add("model.plate.mass_kg", "kg", kPositive, "m4: mass of the plate");
  add("model.plate.inertia_kg_m2", "kg m^2", kPositive,
      "J4: centroidal moment of inertia of the plate");
  add("model.plate.b1_m", "m", kPositive, "O1O3 = O2O4 before delta_b_m (b1 - Db must stay > 0)");
  add("model.plate.b2_m", "m", kPositive, "O3O5 = O4O6 before delta_b_m (b2 + Db must stay > 0)");
  add("model.plate.b3_m", "m", kAny, "O2 to the plate's mass centre S4, along the plate");
  add("model.plate.b4_m", "m", kAny, "O2 to S4, normal to the plate (downwards)");

  for (int k = 1; k <= 3; ++k) {
    const std::string p = "model.link" + std::to_string(k) + ".";
    const std::string n = std::to_string(k);
    add(p + "mass_kg", "kg", kPositive, "m" + n + ": mass of link " + n);
    add(p + "inertia_kg_m2", "kg m^2", kNonNegative,
        "J" + n + ": centroidal moment of inertia of link " + n +
            " (0.4167 as printed; 0.714 under paper_reproduction, from Je = 3005.892)");
    add(p + "length_m", "m", kPositive,
        "l" + n + ": natural length of link " + n +
            (k == 2 ? " before delta_l_m (l2 + Dl must stay > 0)" : ""));
    add(p + "com_distance_m", "m", kNonNegativeRelative,
        "d" + n + ": ground hinge to the mass centre of link " + n + "; must be <= l" + n);
    add(p + "stiffness_n_per_m", "N/m", kPositive,
        "c" + n + ": stiffness of member " + n + " (overrides model.stiffness_n_per_m)");
    add(p + "viscosity_n_s_per_m", "N s/m", kNonNegative,
        "beta" + n + ": dashpot viscosity of member " + n +
            " (overrides the model's value; exclusive with " + p + "damping_factor)");
    add(p + "damping_factor", "1", kDampingFactor,
        "D" + n + ": beta" + n + " = 2 D" + n + " sqrt(3 c" + n +
            " m4) / 3 (overrides the model's value; exclusive with " + p + "viscosity_n_s_per_m)");
  }
  const char* hinge_place[6] = {"O1 (ground, link 1)", "O2 (plate, link 1)",  "O3 (ground, link 2)",
                                "O4 (plate, link 2)",  "O5 (ground, link 3)", "O6 (plate, link 3)"};
  for (int j = 1; j <= 6; ++j) {
    const std::string p = "model.hinge" + std::to_string(j) + ".";
    const std::string n = std::to_string(j);
    add(p + "friction_radius_m", "m", kNonNegative,
        "r" + n + ": friction radius of hinge " + hinge_place[j - 1] +
            " (overrides model.friction_radius_m)");
    add(p + "friction_torque_nm", "N m", kNonNegative,
        "M" + n + "0: friction torque of hinge " + hinge_place[j - 1] +
            " (overrides model.friction_torque_nm)");
  }

  add("model.friction_law.static_ratio", "1", kStaticRatio,
      "mu_s / mu_d of the regularised law: the static friction arm and preload are this times "
      "r_j and M_j0");
  add("model.friction_law.stiction_velocity_rad_s", "rad/s", kStictionVelocity,
      "v_s of the regularised law: relative hinge rate at which the static value is reached");
  add("model.friction_law.transition_velocity_rad_s", "rad/s", kPositiveRelative,
      "v_t of the regularised law: rate from which the dynamic value holds; must be >= "
      "stiction_velocity_rad_s (default 1.5 times it)");

  add("initial.equilibrium.phi1_deg", "deg", kBelowRightAngle,
      "phi1(0) of the static equilibrium; |phi1| < 90");
  add("initial.equilibrium.l1_offset_m", "m", kAny,
      "added to the equilibrium's L1 (after the -Dl of start_short_by_delta_l); the total offset "
      "must be "
      "smaller than 10 % of l1");
  add("initial.equilibrium.phi7_offset_deg", "deg", kBelowRightAngle,
      "added to the equilibrium's phi7");
  add("initial.equilibrium.phi1_dot_rad_s", "rad/s", kAny,
      "phi1dot(0) at the equilibrium position");
  add("initial.equilibrium.l1_dot_m_s", "m/s", kAny, "L1dot(0) at the equilibrium position");
  add("initial.equilibrium.phi7_dot_rad_s", "rad/s", kAny,
      "phi7dot(0) at the equilibrium position");
  add("initial.explicit_state.phi1_deg", "deg", kBelowRightAngle, "explicit phi1(0); |phi1| < 90");
  add("initial.explicit_state.l1_m", "m", kPositiveRelative,
      "explicit L1(0) = l1 + s1 (default l1); must be within 10 % of l1");
  add("initial.explicit_state.phi7_deg", "deg", kBelowRightAngle, "explicit phi7(0); |phi7| < 90");
  add("initial.explicit_state.phi1_dot_rad_s", "rad/s", kAny, "explicit phi1dot(0)");
  add("initial.explicit_state.l1_dot_m_s", "m/s", kAny, "explicit L1dot(0)");
  add("initial.explicit_state.phi7_dot_rad_s", "rad/s", kAny, "explicit phi7dot(0)");

  add("solver.friction_tolerance_nm", "N m", kPositive,
      "friction iteration stops when max |M[s+1] - M[s]| is below this");
  add_integer("solver.friction_max_iterations", 1, 10000,
              "iteration cap of one friction-system solve");
  add("solver.step_s", "s", kStep, "h: RK4 step (the paper: 1e-3); first step of DP45");
  add("solver.relative_tolerance", "1", kPositive, "DP45 error control, relative");
  add("solver.absolute_tolerance", "1", kPositive, "DP45 error control, absolute (state units)");
  add("solver.max_step_s", "s", kStep, "DP45 largest step");
  add("solver.min_step_s", "s", kStep, "DP45 smallest step: a step rejected below it ends the run");
  // 1e15: integers up to 2^53 are exact as doubles, and 1e15 attempts are years of CPU.
  add_integer("solver.max_step_attempts", 1, 1e15,
              "step budget: most step attempts (RK4 steps; DP45 accepted + rejected); beyond it "
              "the run ends with RUN_STATUS_STEP_LIMIT");

  add_integer("stop.semicycles", 1, 1000, "STOP_SEMICYCLES: number of reversals of phi1dot");
  add("stop.final_time_s", "s", kPositive, "STOP_FINAL_TIME: end time (required with that kind)");
  add("stop.max_time_s", "s", kPositive,
      "safety limit for the semicycle stop kinds (status TIME_LIMIT)");
  return t;
}

std::string FormatNumber(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

// The rule a value broke. A range whose maximum is only the magnitude limit
// names the side the value is on ("must be > 0", "must be <= 1e+15"): the
// limit is a guard, not the quantity's rule.
std::string RuleText(const ParameterSpec& s, double value) {
  if (!s.integer && s.max == kMaxMagnitude) {
    if (value > s.max)
      return "must be <= " + FormatNumber(s.max) + " (the largest magnitude accepted)";
    ParameterSpec lower = s;
    lower.max = kInf;
    return RuleText(lower, value);
  }
  const bool has_min = std::isfinite(s.min), has_max = std::isfinite(s.max);
  if (s.integer) return "must be an integer in " + FormatNumber(s.min) + ".." + FormatNumber(s.max);
  if (has_min && has_max && s.min == -s.max && s.min_exclusive && s.max_exclusive)
    return "must satisfy |value| < " + FormatNumber(s.max);
  if (has_min && has_max)
    return std::string("must be in ") + (s.min_exclusive ? "(" : "[") + FormatNumber(s.min) + ", " +
           FormatNumber(s.max) + (s.max_exclusive ? ")" : "]");
  if (has_min)
    return std::string("must be ") + (s.min_exclusive ? "> " : ">= ") + FormatNumber(s.min);
  if (has_max)
    return std::string("must be ") + (s.max_exclusive ? "< " : "<= ") + FormatNumber(s.max);
  return "must be a finite number";
}

}  // namespace

const std::vector<ParameterSpec>& ScenarioParameterSpecs() {
  static const std::vector<ParameterSpec> specs = BuildSpecs();
  return specs;
}

const ParameterSpec* FindParameterSpec(std::string_view path) {
  static const std::unordered_map<std::string_view, const ParameterSpec*> index = [] {
    std::unordered_map<std::string_view, const ParameterSpec*> m;
    for (const ParameterSpec& s : ScenarioParameterSpecs()) m.emplace(s.path, &s);
    return m;
  }();
  auto it = index.find(path);
  return it == index.end() ? nullptr : it->second;
}

Status CheckRange(const ParameterSpec& spec, double value) {
  bool ok = std::isfinite(value);
  if (ok && std::isfinite(spec.min)) ok = spec.min_exclusive ? value > spec.min : value >= spec.min;
  if (ok && std::isfinite(spec.max)) ok = spec.max_exclusive ? value < spec.max : value <= spec.max;
  if (ok && spec.integer) ok = std::floor(value) == value;
  if (ok) return Status::Ok();
  if (!std::isfinite(value)) return Status::InvalidArgument(spec.path, "must be a finite number");
  return Status::InvalidArgument(spec.path, RuleText(spec, value));
}

}  // namespace swingplate::convert
