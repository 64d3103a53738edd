// Kinematics (eqs 1-7): analytic Jacobians and acceleration biases against
// central finite differences along q(t) = q + qdot t + qddot t^2 / 2.
#include "solver/kinematics.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "test_scenarios.h"

namespace swingplate {
namespace {

Kinematics At(const Parameters& p, const testing::RandomState& s, double t) {
  Kinematics k;
  const Eigen::Vector3d q = s.q + s.qdot * t + 0.5 * s.qddot * t * t;
  const Eigen::Vector3d qd = s.qdot + s.qddot * t;
  EvaluateKinematics(p, q, qd, &k, true);
  return k;
}

TEST(Kinematics, MatchesPaperEquationsOneToSeven) {
  const Parameters p = testing::AsymmetricParameters();
  std::mt19937 rng(1);
  for (int trial = 0; trial < 20; ++trial) {
    const testing::RandomState s = testing::MakeRandomState(rng);
    const Kinematics k = At(p, s, 0.0);
    const double phi1 = s.q[0], l1 = s.q[1], phi7 = s.q[2];
    // eq 1, 2: tan(phi3) and L2 cos(phi3).
    const double num3 = l1 * std::sin(phi1) - p.b1 * (1 - std::cos(phi7));
    const double den3 = l1 * std::cos(phi1) - p.b1 * std::sin(phi7);
    EXPECT_NEAR(std::tan(k.links[1].angle), num3 / den3, 1e-12);
    EXPECT_NEAR(k.links[1].length * std::cos(k.links[1].angle), den3, 1e-12);
    // eq 3, 4.
    const double b12 = p.b1 + p.b2;
    const double num5 = l1 * std::sin(phi1) - b12 * (1 - std::cos(phi7));
    const double den5 = l1 * std::cos(phi1) - b12 * std::sin(phi7);
    EXPECT_NEAR(std::tan(k.links[2].angle), num5 / den5, 1e-12);
    EXPECT_NEAR(k.links[2].length * std::cos(k.links[2].angle), den5, 1e-12);
    // eqs 5, 7: the plate's mass centre.
    EXPECT_NEAR(k.plate_com.x(),
                l1 * std::cos(phi1) - p.b3 * std::sin(phi7) + p.b4 * std::cos(phi7), 1e-12);
    EXPECT_NEAR(k.plate_com.y(),
                l1 * std::sin(phi1) + p.b3 * std::cos(phi7) + p.b4 * std::sin(phi7), 1e-12);
  }
}

TEST(Kinematics, FirstAndSecondDerivativesMatchFiniteDifferences) {
  const Parameters p = testing::AsymmetricParameters();
  std::mt19937 rng(7);
  const double dt = 1e-5;
  for (int trial = 0; trial < 50; ++trial) {
    const testing::RandomState s = testing::MakeRandomState(rng);
    const Kinematics k0 = At(p, s, 0.0), kp = At(p, s, dt), km = At(p, s, -dt);
    for (int i = 0; i < 3; ++i) {
      const LinkKinematics& l = k0.links[static_cast<size_t>(i)];
      const double length_rate = (kp.links[i].length - km.links[i].length) / (2 * dt);
      const double angle_rate = (kp.links[i].angle - km.links[i].angle) / (2 * dt);
      const double length_acc =
          (kp.links[i].length - 2 * l.length + km.links[i].length) / (dt * dt);
      const double angle_acc = (kp.links[i].angle - 2 * l.angle + km.links[i].angle) / (dt * dt);
      EXPECT_NEAR(l.length_rate, length_rate, 1e-8) << "link " << i + 1;
      EXPECT_NEAR(l.angle_rate, angle_rate, 1e-8) << "link " << i + 1;
      EXPECT_NEAR(l.d_length.dot(s.qdot), length_rate, 1e-8);
      EXPECT_NEAR(l.d_angle.dot(s.qdot), angle_rate, 1e-8);
      EXPECT_NEAR(l.d_length.dot(s.qddot) + l.length_acc_bias, length_acc, 2e-4)
          << "link " << i + 1;
      EXPECT_NEAR(l.d_angle.dot(s.qddot) + l.angle_acc_bias, angle_acc, 2e-4) << "link " << i + 1;
    }
    const Vector2 v = (kp.plate_com - km.plate_com) / (2 * dt);
    const Vector2 a = (kp.plate_com - 2 * k0.plate_com + km.plate_com) / (dt * dt);
    EXPECT_NEAR((k0.plate_com_jacobian * s.qdot - v).norm(), 0.0, 1e-8);
    EXPECT_NEAR((k0.plate_com_velocity - v).norm(), 0.0, 1e-8);
    EXPECT_NEAR((k0.plate_com_jacobian * s.qddot + k0.plate_com_acc_bias - a).norm(), 0.0, 2e-4);
    // Relative hinge angles and their rates.
    const Vector6 theta_rate = (kp.theta - km.theta) / (2 * dt);
    EXPECT_LT((k0.theta_rate - theta_rate).cwiseAbs().maxCoeff(), 1e-8);
  }
}

TEST(Kinematics, UnitVectorsAreOrthonormal) {
  const Parameters p = testing::AsymmetricParameters();
  std::mt19937 rng(3);
  const Kinematics k = At(p, testing::MakeRandomState(rng), 0.0);
  for (const LinkKinematics& l : k.links) {
    EXPECT_NEAR(l.u.norm(), 1.0, 1e-15);
    EXPECT_NEAR(l.u.dot(l.w), 0.0, 1e-15);
    EXPECT_NEAR(l.u.x() * l.w.y() - l.u.y() * l.w.x(), 1.0, 1e-15);  // w is u turned +90 deg
  }
}

// The RK stages take their trig from the step start by the addition theorems
// (AngleTrig::Advanced): it must agree with libm to a few ulp over the whole
// allowed increment, at angles of either sign, and so must the kinematics.
TEST(Kinematics, AdvancedTrigMatchesLibmToRoundOff) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> angle(-1.2, 1.2),
      step(-AngleTrig::kMaxIncrement, AngleTrig::kMaxIncrement);
  double worst = 0.0;
  for (int trial = 0; trial < 20000; ++trial) {
    const double a1 = angle(rng), a7 = 0.1 * angle(rng);
    const double d1 = trial % 4 == 0 ? step(rng) * 1e-3 : step(rng), d7 = step(rng);
    // As in the run loop: the stage angle is a double, the increment is its
    // difference from the reference.
    const double b1 = a1 + d1, b7 = a7 + d7;
    const AngleTrig advanced = AngleTrig::Of(a1, a7).Advanced(b1 - a1, b7 - a7);
    const AngleTrig exact = AngleTrig::Of(b1, b7);
    worst = std::max({worst, std::abs(advanced.cos_phi1 - exact.cos_phi1),
                      std::abs(advanced.sin_phi1 - exact.sin_phi1),
                      std::abs(advanced.cos_phi7 - exact.cos_phi7),
                      std::abs(advanced.sin_phi7 - exact.sin_phi7)});
  }
  EXPECT_LT(worst, 8 * std::numeric_limits<double>::epsilon());

  const Parameters p = testing::AsymmetricParameters();
  const testing::RandomState s = testing::MakeRandomState(rng);
  const Eigen::Vector3d q0 = s.q, q1 = s.q + Eigen::Vector3d(0.01, 0.0, -0.004);
  Kinematics from_libm, from_advanced;
  EvaluateKinematics(p, q1, s.qdot, &from_libm, false);
  EvaluateKinematics(p, q1, s.qdot,
                     AngleTrig::Of(q0[0], q0[2]).Advanced(q1[0] - q0[0], q1[2] - q0[2]),
                     &from_advanced, false);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(from_advanced.links[static_cast<size_t>(i)].length,
                from_libm.links[static_cast<size_t>(i)].length, 1e-15);
    EXPECT_NEAR(from_advanced.links[static_cast<size_t>(i)].angle_rate,
                from_libm.links[static_cast<size_t>(i)].angle_rate, 1e-13);
  }
  EXPECT_LT((from_advanced.plate_com - from_libm.plate_com).norm(), 1e-15);
}

}  // namespace
}  // namespace swingplate
