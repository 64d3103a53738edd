// Scenario: everything one simulation run needs, resolved to plain numbers.
//
// The API's Scenario message (proto/swingplate/v1/scenario.proto) is converted
// into this struct by server/convert; the solver itself never sees protobuf.
// Units: SI, angles in radians.
//
// Thread safety: plain values.
#pragma once

#include <Eigen/Core>
#include <cstdint>

#include "solver/parameters.h"
#include "status/status.h"

namespace swingplate {

using Vector3 = Eigen::Matrix<double, 3, 1>;

// How the state at t = 0 is chosen. Generalized coordinates q = (phi1, L1, phi7)
// (docs/model.md "Bodies and coordinates").
struct InitialCondition {
  enum class Kind {
    // Static equilibrium at phi1 = phi1_0 under gravity and a horizontal force F
    // at S4 (unknowns L1, phi7, F; no friction at rest), then offset.
    kEquilibrium,
    // q = position, qdot = velocity as given.
    kExplicit,
  };
  Kind kind = Kind::kEquilibrium;
  double phi1_0 = -30.0 * 3.14159265358979323846 / 180.0;  // [rad]
  // Added to the equilibrium's L1 [m] and phi7 [rad]. The paper-reproduction
  // preset sets l1_offset = -Dl (docs/model.md reading 3).
  double l1_offset = 0.0;
  double phi7_offset = 0.0;
  Vector3 position = Vector3(0.0, 1.0, 0.0);  // explicit q
  Vector3 velocity = Vector3::Zero();         // qdot at t = 0 (both kinds)
};

enum class FrictionMethod {
  kFixedPoint,  // the paper's iteration M[s+1] = f(M[s]) (section 3)
  kNewton,      // Newton on the six torques; reactions are affine in M (eq 14)
};

enum class DynamicsFormulation {
  kLagrange,     // accelerations from eq 9, reactions from the links' equilibrium
  kNewtonEuler,  // the 12 Newton-Euler equations of the four bodies, one solve
};

enum class IntegratorKind {
  kRungeKutta4,     // classical RK4, fixed step (the paper)
  kDormandPrince45  // embedded 5(4) pair with error control
};

struct SolverOptions {
  FrictionMethod friction_method = FrictionMethod::kFixedPoint;
  DynamicsFormulation formulation = DynamicsFormulation::kLagrange;
  double friction_tolerance = 1e-9;  // max |M[s+1] - M[s]| [N m]
  int friction_max_iterations = 100;
  IntegratorKind integrator = IntegratorKind::kRungeKutta4;
  double step = 1e-3;                 // h [s] (RK4; initial step for DP45)
  double relative_tolerance = 1e-8;   // DP45 error control
  double absolute_tolerance = 1e-10;  // DP45 error control
  double max_step = 1e-3;             // DP45 [s]
  double min_step = 1e-9;             // DP45 [s]; below it the run fails
  // Step budget: the most step attempts the run may make, >= 1. An attempt is
  // one application of the integrator's formula from the current accepted
  // state (RK4: one step; DP45: one trial step, accepted, rejected by the
  // error test or failed in a friction solve), i.e. the work actually done;
  // the evaluation at t = 0 is not one. A run whose stop condition is not
  // reached within the budget ends with RunStatus::kStepLimit at the last
  // accepted step. The default (1e8 attempts, minutes of one core) bounds a
  // run that nobody limited; a service lowers it to its own limit.
  std::uint64_t max_step_attempts = 100'000'000;
};

struct StopCondition {
  enum class Kind {
    kFirstSemicycle,  // phi1dot returns to 0 (the paper's tau)
    kSemicycles,      // after `semicycles` reversals of phi1dot
    kFinalTime,       // t = final_time
    // Until the plate comes to rest (Summary::rest): stuck under the
    // stick-slip law, or creeping inside the stiction band for
    // kRestDwell under the regularised law.
    kAtRest,
  };
  Kind kind = Kind::kFirstSemicycle;
  int semicycles = 1;
  double final_time = 1.0;  // [s]
  double max_time = 20.0;   // [s] safety limit for the semicycle kinds
};

struct Scenario {
  Parameters parameters;
  InitialCondition initial;
  SolverOptions solver;
  StopCondition stop;
};

// Validates parameters, initial condition, options and stop condition,
// reporting every problem (InvalidArguments, one per field, capped as
// status/problem_list.h states).
Status ValidateScenario(const Scenario& s);

}  // namespace swingplate
