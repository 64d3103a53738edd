// FrictionSolver: the implicit friction system of eqs 11-14 at one state.
// (The regularised law replaces s_j below by its factor g_j, |g_j| <= mu_s / mu_d.)
//
// With the reactions affine in the torques, (N_j, T_j) = F_j(M) = f0_j + G_j M
// (dynamics.h), the friction law eq 11 reads
//   M_j = s_j (r_j |F_j(M)| + M_j0),   s_j = sgn(thetadot_j),
// six equations in six unknowns (the signs are fixed by the state's
// velocities). Two methods:
//   * fixed point (the paper): M[s+1] = f(M[s]) until max|M[s+1] - M[s]| <= tol;
//   * Newton on R(M) = M - f(M) with the exact Jacobian I - df/dM.
// Locking diagnosis (docs/model.md "Friction"): the map f is a contraction in the
// max norm with constant kappa = max_j r_j |s_j| |(sum_l |G_Nj,l|, sum_l |G_Tj,l|)|_2
// (an upper bound of its Lipschitz constant). kappa < 1 proves a unique solution. Otherwise a
// converged solution with det(I - df/dM) <= 0 proves there is a second one (several solutions), and
// an iteration that fails with kappa >= 1 is reported as locking (no solution);
// failure with kappa < 1 is non-convergence.
//
// Thread safety: a FrictionSolver holds only options; Solve is const and
// allocation-free.
#pragma once

#include "solver/dynamics.h"
#include "solver/scenario.h"

namespace swingplate {

enum class FrictionOutcome { kConverged, kNotConverged, kLocking };

struct FrictionSolution {
  Vector6 torques = Vector6::Zero();   // M_j [N m], signed as eq 11
  Vector12 forces = Vector12::Zero();  // N_j, T_j at the solution (NaN unless requested, see Solve)
  int iterations = 0;
  double last_correction = 0.0;    // max |M change| of the last iteration
  double contraction_bound = 0.0;  // kappa
  FrictionOutcome outcome = FrictionOutcome::kConverged;
};

struct FrictionLaw {
  Vector6 radius;  // r_j
  Vector6 torque;  // M_j0
  FrictionLawParameters shape;
  static FrictionLaw FromParameters(const Parameters& p);
};

// sgn(thetadot_j) in {-1, 0, +1}.
Vector6 FrictionSigns(const Vector6& theta_rate);

// The factor g_j that multiplies the capacity r_j |F_j| + M_j0 in the law
// (docs/model.md "Friction laws"): sgn(thetadot_j) for the paper's law (eq 11,
// returned as `signs` itself), the smooth regularised g(thetadot_j) otherwise.
// The friction system keeps the form M_j = g_j (r_j |F_j(M)| + M_j0) with g_j
// fixed by the state, so both laws share one solver.
Vector6 FrictionFactors(const FrictionLaw& law, const Vector6& theta_rate, const Vector6& signs);

// The regularised g(v) of one hinge: an odd C1 curve through 0 reaching the
// static ratio at |v| = v_s and 1 (dynamic) from |v| = v_t on (Adams' STEP).
double RegularisedFactor(const FrictionLawParameters& shape, double rate);

class FrictionSolver {
 public:
  FrictionSolver(FrictionLaw law, FrictionMethod method, double tolerance, int max_iterations)
      : law_(law), method_(method), tolerance_(tolerance), max_iterations_(max_iterations) {}

  // `start` is the first iterate M[0] (the paper uses M_j0; the run loop
  // warm-starts from the previous solution). With with_forces = false a
  // converged fixed-point solution leaves `forces` NaN: the intermediate
  // Runge-Kutta stages need only the torques, and the final 12x6 product
  // was a twentieth of their cost.
  void Solve(const AffineLoads& loads, const Vector6& signs, const Vector6& start,
             FrictionSolution* out, bool with_forces = true) const;

  // f(M): the right-hand side of eq 11 for given torques.
  Vector6 Map(const AffineLoads& loads, const Vector6& signs, const Vector6& torques) const;

 private:
  double ContractionBound(const AffineLoads& loads, const Vector6& signs) const;
  void SolveFixedPoint(const AffineLoads& loads, const Vector6& signs, bool with_forces,
                       FrictionSolution* out) const;
  void SolveNewton(const AffineLoads& loads, const Vector6& signs, FrictionSolution* out) const;
  // df/dM at M (6x6).
  Eigen::Matrix<double, 6, 6> MapJacobian(const AffineLoads& loads, const Vector6& signs,
                                          const Vector12& forces) const;

  FrictionLaw law_;
  FrictionMethod method_;
  double tolerance_;
  int max_iterations_;
};

}  // namespace swingplate
