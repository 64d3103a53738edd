#include "solver/scenario.h"

#include <cmath>

namespace swingplate {
namespace {

constexpr double kHalfPi = 1.57079632679489661923;

// Adds `rule` at `field` when v is not finite or `ok` is false.
void Check(double v, bool ok, const char* field, const char* rule, ProblemList* problems) {
  if (!std::isfinite(v)) {
    problems->Add(field, "must be a finite number");
  } else if (!ok) {
    problems->Add(field, rule);
  }
}

void ValidateInitial(const InitialCondition& ic, double l1, ProblemList* problems) {
  if (ic.kind == InitialCondition::Kind::kEquilibrium) {
    Check(ic.phi1_0, std::abs(ic.phi1_0) < kHalfPi, "initial.equilibrium.phi1_deg",
          "must satisfy |phi1| < 90", problems);
    Check(ic.l1_offset, std::abs(ic.l1_offset) < 0.1 * l1, "initial.equilibrium.l1_offset_m",
          "must be smaller than 10 % of link 1's length", problems);
    Check(ic.phi7_offset, std::abs(ic.phi7_offset) < kHalfPi, "initial.equilibrium.phi7_offset_deg",
          "must satisfy |offset| < 90", problems);
  } else {
    Check(ic.position[0], std::abs(ic.position[0]) < kHalfPi, "initial.explicit_state.phi1_deg",
          "must satisfy |phi1| < 90", problems);
    Check(ic.position[1], ic.position[1] > 0.9 * l1 && ic.position[1] < 1.1 * l1,
          "initial.explicit_state.l1_m", "must be within 10 % of link 1's natural length",
          problems);
    Check(ic.position[2], std::abs(ic.position[2]) < kHalfPi, "initial.explicit_state.phi7_deg",
          "must satisfy |phi7| < 90", problems);
  }
  const char* vnames[3] = {"initial.explicit_state.phi1_dot_rad_s",
                           "initial.explicit_state.l1_dot_m_s",
                           "initial.explicit_state.phi7_dot_rad_s"};
  for (int i = 0; i < 3; ++i) Check(ic.velocity[i], true, vnames[i], "", problems);
}

void ValidateSolver(const SolverOptions& o, ProblemList* problems) {
  Check(o.friction_tolerance, o.friction_tolerance > 0, "solver.friction_tolerance_nm",
        "must be > 0", problems);
  if (o.friction_max_iterations < 1 || o.friction_max_iterations > 10000)
    problems->Add("solver.friction_max_iterations", "must be in 1..10000");
  Check(o.step, o.step > 0 && o.step <= 0.1, "solver.step_s", "must be in (0, 0.1]", problems);
  if (o.integrator == IntegratorKind::kDormandPrince45) {
    Check(o.relative_tolerance, o.relative_tolerance > 0, "solver.relative_tolerance",
          "must be > 0", problems);
    Check(o.absolute_tolerance, o.absolute_tolerance > 0, "solver.absolute_tolerance",
          "must be > 0", problems);
    const bool max_ok = std::isfinite(o.max_step) && o.max_step > 0 && o.max_step <= 0.1;
    Check(o.max_step, max_ok, "solver.max_step_s", "must be in (0, 0.1]", problems);
    if (max_ok)
      Check(o.min_step, o.min_step > 0 && o.min_step <= o.max_step, "solver.min_step_s",
            "must be in (0, solver.max_step_s]", problems);
  }
  if (o.max_step_attempts < 1) problems->Add("solver.max_step_attempts", "must be >= 1");
}

void ValidateStop(const StopCondition& st, FrictionLawKind s_law_kind, ProblemList* problems) {
  if (st.kind == StopCondition::Kind::kSemicycles && (st.semicycles < 1 || st.semicycles > 1000))
    problems->Add("stop.semicycles", "must be in 1..1000");
  if (st.kind == StopCondition::Kind::kAtRest && s_law_kind == FrictionLawKind::kKineticCoulomb)
    problems->Add("stop.kind",
                  "STOP_AT_REST needs a friction law that can rest (model.friction_law.kind "
                  "REGULARISED or STICK_SLIP); the paper's law ends in friction locking");
  if (st.kind == StopCondition::Kind::kFinalTime)
    Check(st.final_time, st.final_time > 0, "stop.final_time_s", "must be > 0", problems);
  Check(st.max_time, st.max_time > 0, "stop.max_time_s", "must be > 0", problems);
}

}  // namespace

Status ValidateScenario(const Scenario& s) {
  ProblemList problems;
  ValidateParameters(s.parameters, &problems);
  ValidateInitial(s.initial, s.parameters.links[0].length, &problems);
  ValidateSolver(s.solver, &problems);
  ValidateStop(s.stop, s.parameters.friction_law.kind, &problems);
  return problems.ToStatus();
}

}  // namespace swingplate
