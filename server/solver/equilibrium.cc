#include "solver/equilibrium.h"

#include <Eigen/LU>
#include <cmath>
#include <unsupported/Eigen/AutoDiff>

namespace swingplate {
namespace {

// Static generalized forces written once for any scalar type, so that Newton's
// Jacobian is exact (AutoDiff) and the residual is evaluated in plain double.
// Same formulas as kinematics.cc / dynamics.cc restricted to qdot = 0.
template <typename S>
Eigen::Matrix<S, 3, 1> StaticForces(const Parameters& p, double phi1, const S& l1, const S& phi7,
                                    const S& force) {
  using std::cos;
  using std::sin;
  using std::sqrt;
  using V2 = Eigen::Matrix<S, 2, 1>;
  const double c1 = std::cos(phi1), s1 = std::sin(phi1);
  const S c7 = cos(phi7), s7 = sin(phi7);
  const V2 u1{S(c1), S(s1)}, w1{S(-s1), S(c1)};
  const V2 e(-s7, c7), n(c7, s7);
  const V2 o2 = l1 * u1;
  Eigen::Matrix<S, 3, 1> q;
  // Link 1: gravity moment and member force along L1.
  const LinkParameters& k1 = p.links[0];
  q[0] = S(-k1.mass * p.gravity * k1.com_distance * s1);
  q[1] = -k1.stiffness * (l1 - k1.length);
  q[2] = S(0.0);
  for (int i = 1; i < 3; ++i) {
    const LinkParameters& lk = p.links[static_cast<size_t>(i)];
    const double a = (i == 1) ? p.b1 : p.b1 + p.b2;
    const V2 r = o2 + a * e - V2(S(0.0), S(a));
    const S length = sqrt(r.dot(r));
    const V2 u = r / length;
    const V2 w(-u.y(), u.x());
    // dr/dq columns: L1 w1, u1, -a n.
    const Eigen::Matrix<S, 3, 1> d_length(l1 * u.dot(w1), u.dot(u1), -a * u.dot(n));
    const Eigen::Matrix<S, 3, 1> d_angle =
        Eigen::Matrix<S, 3, 1>(l1 * w.dot(w1), w.dot(u1), -a * w.dot(n)) / length;
    const S member = lk.stiffness * (length - lk.length);
    q += (-lk.mass * p.gravity * lk.com_distance) * u.y() * d_angle - member * d_length;
  }
  // Plate: gravity along x and F along y at S4; dS4/dq = [L1 w1, u1, -b3 n + b4 e].
  const V2 d_phi7 = -p.b3 * n + p.b4 * e;
  const S wx = p.plate_mass * p.gravity;
  q[0] += wx * l1 * w1.x() + force * l1 * w1.y();
  q[1] += wx * u1.x() + force * u1.y();
  q[2] += wx * d_phi7.x() + force * d_phi7.y();
  return q;
}

}  // namespace

Eigen::Vector3d StaticGeneralizedForces(const Parameters& p, const Eigen::Vector3d& q,
                                        double force) {
  return StaticForces<double>(p, q[0], q[1], q[2], force);
}

Result<StaticEquilibrium> SolveStaticEquilibrium(const Parameters& p, double phi1) {
  using AD = Eigen::AutoDiffScalar<Eigen::Vector3d>;
  double total_mass = p.plate_mass;
  for (const LinkParameters& l : p.links) total_mass += l.mass;
  const double weight = total_mass * p.gravity;
  double c_sum = 0.0;
  for (const LinkParameters& l : p.links) c_sum += l.stiffness;
  // Start: rigid-pendulum balance F = W tan(phi1), members sharing the load.
  Eigen::Vector3d z(p.links[0].length + weight / (std::cos(phi1) * c_sum), 0.0,
                    weight * std::tan(phi1));
  StaticEquilibrium eq;
  for (int it = 1; it <= 50; ++it) {
    const AD l1(z[0], 3, 0), phi7(z[1], 3, 1), force(z[2], 3, 2);
    const Eigen::Matrix<AD, 3, 1> r = StaticForces<AD>(p, phi1, l1, phi7, force);
    Eigen::Vector3d value;
    Eigen::Matrix3d jac;
    for (int i = 0; i < 3; ++i) {
      value[i] = r[i].value();
      jac.row(i) = r[i].derivatives().transpose();
    }
    const Eigen::Vector3d step = jac.fullPivLu().solve(-value);
    if (!step.allFinite())
      return Status::FailedPrecondition("static equilibrium: singular Jacobian");
    z += step;
    eq.iterations = it;
    // Converged when the update is at the level of round-off (a few ulp).
    if (std::abs(step[0]) <= 1e-14 * p.links[0].length && std::abs(step[1]) <= 1e-14 &&
        std::abs(step[2]) <= 1e-12 * weight) {
      break;
    }
    if (it == 50)
      return Status::FailedPrecondition(
          "static equilibrium: Newton did not converge in 50 iterations");
  }
  eq.l1 = z[0];
  eq.phi7 = z[1];
  eq.force = z[2];
  eq.residual =
      StaticGeneralizedForces(p, Eigen::Vector3d(phi1, z[0], z[1]), z[2]).cwiseAbs().maxCoeff();
  if (!(eq.l1 > 0.5 * p.links[0].length && eq.l1 < 1.5 * p.links[0].length) ||
      std::abs(eq.phi7) > 1.0)
    return Status::FailedPrecondition(
        "static equilibrium: no physical solution (L1 = " + std::to_string(eq.l1) +
        " m, phi7 = " + std::to_string(eq.phi7) + " rad)");
  return eq;
}

}  // namespace swingplate
