#include "solver/friction.h"

#include <cmath>

#include <Eigen/LU>

namespace swingplate {

FrictionLaw FrictionLaw::FromParameters(const Parameters& p) {
  FrictionLaw law;
  for (int j = 0; j < 6; ++j) {
    law.radius[j] = p.hinges[static_cast<size_t>(j)].friction_radius;
    law.torque[j] = p.hinges[static_cast<size_t>(j)].friction_torque;
  }
  return law;
}

Vector6 FrictionSigns(const Vector6& theta_rate) {
  Vector6 s;
  for (int j = 0; j < 6; ++j) s[j] = theta_rate[j] > 0 ? 1.0 : (theta_rate[j] < 0 ? -1.0 : 0.0);
  return s;
}

Vector6 FrictionSolver::Map(const AffineLoads& loads, const Vector6& signs, const Vector6& torques) const {
  const Vector12 f = loads.force0 + loads.force_gain * torques;
  Vector6 m;
  for (int j = 0; j < 6; ++j) {
    const double magnitude = std::sqrt(f[2 * j] * f[2 * j] + f[2 * j + 1] * f[2 * j + 1]);
    m[j] = signs[j] * (law_.radius[j] * magnitude + law_.torque[j]);  // eq 11
  }
  return m;
}

double FrictionSolver::ContractionBound(const AffineLoads& loads, const Vector6& signs) const {
  double kappa = 0.0;
  for (int j = 0; j < 6; ++j) {
    if (signs[j] == 0.0 || law_.radius[j] == 0.0) continue;
    const double row_sum = loads.force_gain.row(2 * j).cwiseAbs().sum() + loads.force_gain.row(2 * j + 1).cwiseAbs().sum();
    kappa = std::max(kappa, law_.radius[j] * row_sum);
  }
  return kappa;
}

Eigen::Matrix<double, 6, 6> FrictionSolver::MapJacobian(const AffineLoads& loads, const Vector6& signs,
                                                        const Vector12& forces) const {
  Eigen::Matrix<double, 6, 6> d;
  for (int j = 0; j < 6; ++j) {
    const double n = forces[2 * j], t = forces[2 * j + 1];
    const double magnitude = std::sqrt(n * n + t * t);
    if (magnitude == 0.0 || signs[j] == 0.0) {
      d.row(j).setZero();
      continue;
    }
    d.row(j) = (signs[j] * law_.radius[j] / magnitude) *
               (n * loads.force_gain.row(2 * j) + t * loads.force_gain.row(2 * j + 1));
  }
  return d;
}

void FrictionSolver::Solve(const AffineLoads& loads, const Vector6& signs, const Vector6& start,
                           FrictionSolution* out) const {
  out->torques = start;
  out->iterations = 0;
  out->contraction_bound = ContractionBound(loads, signs);
  if (method_ == FrictionMethod::kNewton) {
    SolveNewton(loads, signs, out);
  } else {
    SolveFixedPoint(loads, signs, out);
  }
  if (out->outcome == FrictionOutcome::kConverged && out->contraction_bound >= 1.0) {
    // Uniqueness is not guaranteed: a solution where I - df/dM has a
    // non-positive determinant implies a second solution (several solutions).
    const Eigen::Matrix<double, 6, 6> j =
        Eigen::Matrix<double, 6, 6>::Identity() - MapJacobian(loads, signs, out->forces);
    if (j.determinant() <= 0.0) out->outcome = FrictionOutcome::kLocking;
  } else if (out->outcome == FrictionOutcome::kNotConverged && out->contraction_bound >= 1.0) {
    out->outcome = FrictionOutcome::kLocking;
  }
}

void FrictionSolver::SolveFixedPoint(const AffineLoads& loads, const Vector6& signs, FrictionSolution* out) const {
  Vector6 m = out->torques;
  for (int it = 1; it <= max_iterations_; ++it) {
    const Vector6 next = Map(loads, signs, m);
    const double change = (next - m).cwiseAbs().maxCoeff();
    m = next;
    out->iterations = it;
    out->last_correction = change;
    if (!std::isfinite(change)) break;
    if (change <= tolerance_) {
      out->torques = m;
      out->forces = loads.force0 + loads.force_gain * m;
      out->outcome = FrictionOutcome::kConverged;
      return;
    }
  }
  out->torques = m;
  out->forces = loads.force0 + loads.force_gain * m;
  out->outcome = FrictionOutcome::kNotConverged;
}

void FrictionSolver::SolveNewton(const AffineLoads& loads, const Vector6& signs, FrictionSolution* out) const {
  Vector6 m = out->torques;
  for (int it = 1; it <= max_iterations_; ++it) {
    const Vector12 forces = loads.force0 + loads.force_gain * m;
    Vector6 f;
    for (int j = 0; j < 6; ++j)
      f[j] = signs[j] * (law_.radius[j] * std::sqrt(forces[2 * j] * forces[2 * j] + forces[2 * j + 1] * forces[2 * j + 1]) + law_.torque[j]);
    const Eigen::Matrix<double, 6, 6> jac =
        Eigen::Matrix<double, 6, 6>::Identity() - MapJacobian(loads, signs, forces);
    const Vector6 step = jac.partialPivLu().solve(f - m);  // R(M) = M - f(M); jac * dM = -R
    m += step;
    const double change = step.cwiseAbs().maxCoeff();
    out->iterations = it;
    out->last_correction = change;
    if (!std::isfinite(change)) break;
    if (change <= tolerance_) {
      out->torques = m;
      out->forces = loads.force0 + loads.force_gain * m;
      out->outcome = FrictionOutcome::kConverged;
      return;
    }
  }
  out->torques = m;
  out->forces = loads.force0 + loads.force_gain * m;
  out->outcome = FrictionOutcome::kNotConverged;
}

}  // namespace swingplate
