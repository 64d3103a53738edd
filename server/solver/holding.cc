#include "solver/holding.h"

#include <Eigen/Cholesky>
#include <cmath>

#include "solver/dynamics.h"
#include "solver/kinematics.h"

namespace swingplate {

namespace {

// The quasi-static swing direction per unit phi1 (see holding.h).
Eigen::Vector3d SwingDirection(const Parameters& p, const Kinematics& k) {
  Eigen::Matrix2d normal = Eigen::Matrix2d::Zero();
  Eigen::Vector2d rhs = Eigen::Vector2d::Zero();
  for (size_t i = 0; i < 3; ++i) {
    const RowVector3& a = k.links[i].d_length;
    const Eigen::Vector2d tail(a[1], a[2]);
    normal += p.links[i].stiffness * tail * tail.transpose();
    rhs -= p.links[i].stiffness * a[0] * tail;
  }
  const Eigen::Vector2d rest = normal.ldlt().solve(rhs);
  return Eigen::Vector3d(1.0, rest[0], rest[1]);
}

}  // namespace

HoldingTest EvaluateHolding(const Parameters& p, const Eigen::Vector3d& q, double static_ratio) {
  Kinematics k;
  EvaluateKinematics(p, q, Eigen::Vector3d::Zero(), AngleTrig::Of(q[0], q[2]), &k, false);
  AffineLoads loads;
  LagrangeLoads(p, k, &loads);
  const Eigen::Vector3d d = SwingDirection(p, k);
  const Vector6 hinge_rates = HingeAngleJacobian(k) * d;
  HoldingTest out;
  for (int j = 0; j < 6; ++j) {
    const double n = loads.force0[ForceIndexN(j + 1)], t = loads.force0[ForceIndexT(j + 1)];
    const HingeParameters& h = p.hinges[static_cast<size_t>(j)];
    const double capacity =
        static_ratio * (h.friction_radius * std::hypot(n, t) + h.friction_torque);
    out.static_capacity += capacity * std::abs(hinge_rates[j]);
  }
  out.driving_torque = std::abs(GeneralizedForces(p, k).dot(d));
  out.margin = out.static_capacity - out.driving_torque;
  out.holds = out.margin > 0.0;
  return out;
}

}  // namespace swingplate
