#include "solver/friction.h"

#include <Eigen/LU>
#include <cmath>
#include <limits>

namespace swingplate {

FrictionLaw FrictionLaw::FromParameters(const Parameters& p) {
  FrictionLaw law;
  for (int j = 0; j < 6; ++j) {
    law.radius[j] = p.hinges[static_cast<size_t>(j)].friction_radius;
    law.torque[j] = p.hinges[static_cast<size_t>(j)].friction_torque;
  }
  law.shape = p.friction_law;
  return law;
}

namespace {

// Adams' STEP: h0 at x <= x0, h1 at x >= x1, the cubic h0 + (h1 - h0) u^2 (3 - 2u) between.
double CubicStep(double x, double x0, double h0, double x1, double h1) {
  if (x <= x0) return h0;
  if (x >= x1) return h1;
  const double u = (x - x0) / (x1 - x0);
  return h0 + (h1 - h0) * u * u * (3.0 - 2.0 * u);
}

}  // namespace

double RegularisedFactor(const FrictionLawParameters& shape, double rate) {
  const double v = std::abs(rate), vs = shape.stiction_velocity;
  // STEP(v, -v_s, -1, v_s, 1) written in x = v / v_s as x (3 - x^2) / 2 (exactly odd).
  if (v < vs) {
    const double x = rate / vs;
    return shape.static_ratio * 0.5 * x * (3.0 - x * x);
  }
  const double sign = rate > 0 ? 1.0 : -1.0;
  return sign * CubicStep(v, vs, shape.static_ratio, shape.transition_velocity, 1.0);
}

Vector6 FrictionFactors(const FrictionLaw& law, const Vector6& theta_rate, const Vector6& signs) {
  // Stick-slip slips by eq 11 (its static capacities act only at rest).
  if (law.shape.kind != FrictionLawKind::kRegularised) return signs;
  Vector6 g;
  for (int j = 0; j < 6; ++j) g[j] = RegularisedFactor(law.shape, theta_rate[j]);
  return g;
}

Vector6 FrictionSigns(const Vector6& theta_rate) {
  Vector6 s;
  for (int j = 0; j < 6; ++j) s[j] = theta_rate[j] > 0 ? 1.0 : (theta_rate[j] < 0 ? -1.0 : 0.0);
  return s;
}

Vector6 FrictionSolver::Map(const AffineLoads& loads, const Vector6& signs,
                            const Vector6& torques) const {
  Vector12 f = loads.force0;
  f.noalias() += loads.force_gain * torques;
  const Vector12 squares = f.cwiseAbs2();
  Vector6 magnitude;
  for (int j = 0; j < 6; ++j) magnitude[j] = std::sqrt(squares[2 * j] + squares[2 * j + 1]);
  return signs.cwiseProduct(law_.radius.cwiseProduct(magnitude) + law_.torque);  // eq 11
}

double FrictionSolver::ContractionBound(const AffineLoads& loads, const Vector6& signs) const {
  // |f_j(M) - f_j(M')| <= r_j |G_j (M - M')|_2 <= r_j |(sum|G_Nj|, sum|G_Tj|)|_2 |M - M'|_inf.
  // Row sums of |G| as column sums (contiguous, vectorized); one square root
  // of the largest square instead of six.
  const auto& g = loads.force_gain;
  const Vector12 row_sums = (g.col(0).cwiseAbs() + g.col(1).cwiseAbs()) +
                            (g.col(2).cwiseAbs() + g.col(3).cwiseAbs()) +
                            (g.col(4).cwiseAbs() + g.col(5).cwiseAbs());
  const Vector12 squares = row_sums.cwiseAbs2();
  const Vector6 pair_squares =
      Eigen::Map<const Eigen::Matrix<double, 2, 6>>(squares.data()).colwise().sum().transpose();
  const Vector6 weight = signs.cwiseAbs().cwiseProduct(law_.radius);
  return std::sqrt((weight.cwiseAbs2().cwiseProduct(pair_squares)).maxCoeff());
}

Eigen::Matrix<double, 6, 6> FrictionSolver::MapJacobian(const AffineLoads& loads,
                                                        const Vector6& signs,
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
                           FrictionSolution* out, bool with_forces) const {
  out->torques = start;
  out->iterations = 0;
  out->contraction_bound = ContractionBound(loads, signs);
  if (method_ == FrictionMethod::kNewton) {
    SolveNewton(loads, signs, out);
  } else {
    // The uniqueness check below needs the forces when kappa >= 1.
    SolveFixedPoint(loads, signs, with_forces || out->contraction_bound >= 1.0, out);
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

void FrictionSolver::SolveFixedPoint(const AffineLoads& loads, const Vector6& signs,
                                     bool with_forces, FrictionSolution* out) const {
  const double kappa = out->contraction_bound;
  // Largest correction that still proves the error of the new iterate <= tol.
  const double accept =
      kappa < 1.0 ? std::max(tolerance_, tolerance_ * (1.0 - kappa) / std::max(kappa, 1e-300))
                  : tolerance_;
  const double round_off = 8.0 * std::numeric_limits<double>::epsilon();
  const Vector6 scale = signs.cwiseProduct(law_.radius);
  const Vector6 offset = signs.cwiseProduct(law_.torque);
  Vector6 m = out->torques;
  Vector12 f;
  for (int it = 1; it <= max_iterations_; ++it) {
    // eq 14 as six AXPYs on contiguous columns, summed as a tree (the
    // iteration is latency-bound; a row-wise product on the column-major G
    // would not vectorize).
    Vector12 f01 = loads.force_gain.col(0) * m[0], f23 = loads.force_gain.col(2) * m[2],
             f45 = loads.force_gain.col(4) * m[4];
    f01 += loads.force_gain.col(1) * m[1];
    f23 += loads.force_gain.col(3) * m[3];
    f45 += loads.force_gain.col(5) * m[5];
    f = loads.force0 + f45;
    f += f01 + f23;
    // |F_j|^2 = N_j^2 + T_j^2 for the interleaved (N_j, T_j) pairs.
    const Vector12 squares = f.cwiseAbs2();
    const Vector6 magnitude = Eigen::Map<const Eigen::Matrix<double, 2, 6>>(squares.data())
                                  .colwise()
                                  .sum()
                                  .transpose()
                                  .cwiseSqrt();
    const Vector6 next = scale.cwiseProduct(magnitude) + offset;  // eq 11
    const double change = (next - m).cwiseAbs().maxCoeff();
    m = next;
    out->iterations = it;
    out->last_correction = change;
    // A tolerance below the round-off of the torques themselves cannot be met.
    const bool done = change <= accept || change <= round_off * next.cwiseAbs().maxCoeff();
    // maxCoeff may skip a NaN, the sum does not: checked before accepting,
    // and every few iterations so that a NaN ends the iteration early.
    if ((done || it % 4 == 0) && !std::isfinite(next.sum())) {
      out->last_correction = std::numeric_limits<double>::quiet_NaN();
      break;
    }
    if (done) {
      out->torques = m;
      if (with_forces) {
        out->forces = loads.force0;
        for (int c = 0; c < 6; ++c) out->forces += loads.force_gain.col(c) * m[c];
      } else {
        out->forces.setConstant(std::numeric_limits<double>::quiet_NaN());
      }
      out->outcome = FrictionOutcome::kConverged;
      return;
    }
  }
  out->torques = m;
  out->forces = loads.force0 + loads.force_gain * m;
  out->outcome = FrictionOutcome::kNotConverged;
}

void FrictionSolver::SolveNewton(const AffineLoads& loads, const Vector6& signs,
                                 FrictionSolution* out) const {
  Vector6 m = out->torques;
  for (int it = 1; it <= max_iterations_; ++it) {
    const Vector12 forces = loads.force0 + loads.force_gain * m;
    Vector6 f;
    for (int j = 0; j < 6; ++j)
      f[j] = signs[j] * (law_.radius[j] * std::sqrt(forces[2 * j] * forces[2 * j] +
                                                    forces[2 * j + 1] * forces[2 * j + 1]) +
                         law_.torque[j]);
    const Eigen::Matrix<double, 6, 6> jac =
        Eigen::Matrix<double, 6, 6>::Identity() - MapJacobian(loads, signs, forces);
    const Vector6 step = jac.partialPivLu().solve(f - m);  // R(M) = M - f(M); jac * dM = -R
    m += step;
    const double change = step.cwiseAbs().maxCoeff();
    out->iterations = it;
    out->last_correction = change;
    if (!std::isfinite(change)) break;
    // Newton's step is the error estimate; a tolerance below round-off of the
    // torques themselves cannot be met, so that is accepted too.
    if (change <= std::max(tolerance_, 8.0 * std::numeric_limits<double>::epsilon() *
                                           m.cwiseAbs().maxCoeff())) {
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
