// Equilibrium: the initial static state (docs/model.md "Integration, initial
// state"): at phi1 = phi1(0), gravity and a horizontal force F along y at S4
// balance the members, with no friction at rest. Unknowns z = (L1, phi7, F);
// equations: the three generalized forces vanish,
//   Q_i(q) = -dV/dq_i + F dy_S4/dq_i = 0,  i = 1..3  (V as in eq 8).
// Solved by Newton's method with the exact Jacobian from forward-mode automatic
// differentiation (Eigen AutoDiff) of the analytic generalized forces.
//
// Thread safety: pure function.
#pragma once

#include "solver/parameters.h"
#include "solver/summary.h"
#include "status/status.h"

namespace swingplate {

struct StaticEquilibrium {
  double l1 = 0.0;        // L1 [m]
  double phi7 = 0.0;      // [rad]
  double force = 0.0;     // F [N]
  double residual = 0.0;  // max |Q_i| at the solution [N, N m]
  int iterations = 0;
};

// FailedPrecondition if Newton does not converge or the geometry degenerates.
Result<StaticEquilibrium> SolveStaticEquilibrium(const Parameters& p, double phi1);

// Q(q) + F * dy_S4/dq for the given state (used by tests to check residuals).
Eigen::Vector3d StaticGeneralizedForces(const Parameters& p, const Eigen::Vector3d& q,
                                        double force);

}  // namespace swingplate
