#include "solver/scenario.h"

#include <cmath>

namespace swingplate {
namespace {

Status CheckFinite(double v, const char* field) {
  if (!std::isfinite(v)) return Status::InvalidArgument(field, "must be a finite number");
  return Status::Ok();
}

}  // namespace

Status ValidateScenario(const Scenario& s) {
  if (Status st = ValidateParameters(s.parameters); !st.ok()) return st;

  const InitialCondition& ic = s.initial;
  constexpr double kHalfPi = 1.57079632679489661923;
  if (ic.kind == InitialCondition::Kind::kEquilibrium) {
    if (!std::isfinite(ic.phi1_0))
      return Status::InvalidArgument("initial.equilibrium.phi1_deg", "must be a finite number");
    if (std::abs(ic.phi1_0) >= kHalfPi)
      return Status::InvalidArgument("initial.equilibrium.phi1_deg", "must satisfy |phi1| < 90");
    if (Status st = CheckFinite(ic.l1_offset, "initial.equilibrium.l1_offset_m"); !st.ok())
      return st;
    if (std::abs(ic.l1_offset) >= 0.1 * s.parameters.links[0].length)
      return Status::InvalidArgument("initial.equilibrium.l1_offset_m",
                                     "must be smaller than 10 % of link 1's length");
    if (Status st = CheckFinite(ic.phi7_offset, "initial.equilibrium.phi7_offset_deg"); !st.ok())
      return st;
    if (std::abs(ic.phi7_offset) >= kHalfPi)
      return Status::InvalidArgument("initial.equilibrium.phi7_offset_deg",
                                     "must satisfy |offset| < 90");
  } else {
    const char* names[3] = {"initial.explicit_state.phi1_deg", "initial.explicit_state.l1_m",
                            "initial.explicit_state.phi7_deg"};
    for (int i = 0; i < 3; ++i)
      if (Status st = CheckFinite(ic.position[i], names[i]); !st.ok()) return st;
    if (std::abs(ic.position[0]) >= kHalfPi)
      return Status::InvalidArgument(names[0], "must satisfy |phi1| < 90");
    const double l1 = s.parameters.links[0].length;
    if (!(ic.position[1] > 0.9 * l1 && ic.position[1] < 1.1 * l1))
      return Status::InvalidArgument(names[1], "must be within 10 % of link 1's natural length");
    if (std::abs(ic.position[2]) >= kHalfPi)
      return Status::InvalidArgument(names[2], "must satisfy |phi7| < 90");
  }
  const char* vnames[3] = {"initial.explicit_state.phi1_dot_rad_s",
                           "initial.explicit_state.l1_dot_m_s",
                           "initial.explicit_state.phi7_dot_rad_s"};
  for (int i = 0; i < 3; ++i)
    if (Status st = CheckFinite(ic.velocity[i], vnames[i]); !st.ok()) return st;

  const SolverOptions& o = s.solver;
  if (!std::isfinite(o.friction_tolerance) || !(o.friction_tolerance > 0))
    return Status::InvalidArgument("solver.friction_tolerance_nm", "must be > 0");
  if (o.friction_max_iterations < 1 || o.friction_max_iterations > 10000)
    return Status::InvalidArgument("solver.friction_max_iterations", "must be in 1..10000");
  if (!std::isfinite(o.step) || !(o.step > 0))
    return Status::InvalidArgument("solver.step_s", "must be > 0");
  if (o.step > 0.1) return Status::InvalidArgument("solver.step_s", "must be <= 0.1");
  if (o.integrator == IntegratorKind::kDormandPrince45) {
    if (!std::isfinite(o.relative_tolerance) || !(o.relative_tolerance > 0))
      return Status::InvalidArgument("solver.relative_tolerance", "must be > 0");
    if (!std::isfinite(o.absolute_tolerance) || !(o.absolute_tolerance > 0))
      return Status::InvalidArgument("solver.absolute_tolerance", "must be > 0");
    if (!std::isfinite(o.max_step) || !(o.max_step > 0) || o.max_step > 0.1)
      return Status::InvalidArgument("solver.max_step_s", "must be in (0, 0.1]");
    if (!std::isfinite(o.min_step) || !(o.min_step > 0) || o.min_step > o.max_step)
      return Status::InvalidArgument("solver.min_step_s", "must be in (0, solver.max_step_s]");
  }

  if (o.max_step_attempts < 1)
    return Status::InvalidArgument("solver.max_step_attempts", "must be >= 1");

  const StopCondition& st = s.stop;
  if (st.kind == StopCondition::Kind::kSemicycles && (st.semicycles < 1 || st.semicycles > 1000))
    return Status::InvalidArgument("stop.semicycles", "must be in 1..1000");
  if (st.kind == StopCondition::Kind::kFinalTime &&
      (!std::isfinite(st.final_time) || !(st.final_time > 0)))
    return Status::InvalidArgument("stop.final_time_s", "must be > 0");
  if (!std::isfinite(st.max_time) || !(st.max_time > 0))
    return Status::InvalidArgument("stop.max_time_s", "must be > 0");
  return Status::Ok();
}

}  // namespace swingplate
