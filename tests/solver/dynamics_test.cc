// Dynamics: the Lagrange form (eq 9) and the Newton-Euler equations of the
// four bodies are independent formulations and must agree; the reactions must
// satisfy each body's equilibrium; the power balance must hold.
#include "solver/dynamics.h"

#include <gtest/gtest.h>

#include "test_scenarios.h"

namespace swingplate {
namespace {

double Cross(const Vector2& a, const Vector2& b) { return a.x() * b.y() - a.y() * b.x(); }

struct Case {
  Parameters p;
  testing::RandomState s;
  Vector6 m;
  Kinematics k;
};

Case MakeCase(std::mt19937& rng, const Parameters& p) {
  Case c{p, testing::MakeRandomState(rng), Vector6::Zero(), {}};
  std::uniform_real_distribution<double> u(-1000.0, 1000.0);
  for (int j = 0; j < 6; ++j) c.m[j] = u(rng);
  EvaluateKinematics(p, c.s.q, c.s.qdot, &c.k, true);
  return c;
}

TEST(Dynamics, LagrangeAndNewtonEulerAgree) {
  std::mt19937 rng(11);
  for (const Parameters& p :
       {testing::AsymmetricParameters(), PresetParameters(Preset::kAsPrinted)}) {
    for (int trial = 0; trial < 50; ++trial) {
      const Case c = MakeCase(rng, p);
      AffineLoads lagrange, newton_euler;
      LagrangeLoads(p, c.k, &lagrange);
      NewtonEulerLoads(p, c.k, &newton_euler);
      const Eigen::Vector3d a1 = lagrange.qddot0 + lagrange.qddot_gain * c.m;
      const Eigen::Vector3d a2 = newton_euler.qddot0 + newton_euler.qddot_gain * c.m;
      const Vector12 f1 = lagrange.force0 + lagrange.force_gain * c.m;
      const Vector12 f2 = newton_euler.force0 + newton_euler.force_gain * c.m;
      EXPECT_LE((a1 - a2).norm(), 1e-9 * a2.norm()) << "trial " << trial;
      EXPECT_LE((f1 - f2).norm(), 1e-9 * f2.norm()) << "trial " << trial;
    }
  }
}

TEST(Dynamics, ReactionsSatisfyEveryBodysEquilibrium) {
  std::mt19937 rng(5);
  const Parameters p = testing::AsymmetricParameters();
  for (int trial = 0; trial < 50; ++trial) {
    const Case c = MakeCase(rng, p);
    AffineLoads loads;
    LagrangeLoads(p, c.k, &loads);
    const Eigen::Vector3d qdd = loads.qddot0 + loads.qddot_gain * c.m;
    const Vector12 f = loads.force0 + loads.force_gain * c.m;
    Vector2 plate_force(p.plate_mass * p.gravity, 0.0);
    double plate_moment = 0.0;
    for (int i = 0; i < 3; ++i) {
      const LinkParameters& l = p.links[static_cast<size_t>(i)];
      const LinkKinematics& lk = c.k.links[static_cast<size_t>(i)];
      const int jg = 2 * i + 1, jp = 2 * i + 2;
      const Vector2 ground(f[ForceIndexT(jg)], f[ForceIndexN(jg)]);  // T = x, N = y
      const Vector2 plate_on_link = f[ForceIndexN(jp)] * lk.u + f[ForceIndexT(jp)] * lk.w;
      const double phidd = lk.d_angle.dot(qdd) + lk.angle_acc_bias;
      const Vector2 acc = l.com_distance * (phidd * lk.w - lk.angle_rate * lk.angle_rate * lk.u);
      // Link: force balance and moment balance about its mass centre.
      const Vector2 force_residual =
          l.mass * acc - ground - plate_on_link - Vector2(l.mass * p.gravity, 0.0);
      const double moment_residual = l.inertia * phidd - Cross(-l.com_distance * lk.u, ground) -
                                     Cross((lk.length - l.com_distance) * lk.u, plate_on_link) +
                                     c.m[jg - 1] + c.m[jp - 1];
      EXPECT_LT(force_residual.norm(), 1e-9 * p.plate_mass * p.gravity);
      EXPECT_LT(std::abs(moment_residual), 1e-9 * p.plate_mass * p.gravity);
      plate_force -= plate_on_link;
      plate_moment += Cross(c.k.plate_hinges[i] - c.k.plate_com, -plate_on_link) + c.m[jp - 1];
      // eq 12: the member force.
      EXPECT_NEAR(f[ForceIndexN(jp)],
                  l.stiffness * (lk.length - l.length) + l.viscosity * lk.length_rate, 1e-6);
    }
    const Vector2 plate_acc = c.k.plate_com_jacobian * qdd + c.k.plate_com_acc_bias;
    EXPECT_LT((p.plate_mass * plate_acc - plate_force).norm(), 1e-9 * p.plate_mass * p.gravity);
    EXPECT_LT(std::abs(p.plate_inertia * qdd[2] - plate_moment), 1e-9 * p.plate_mass * p.gravity);
  }
}

TEST(Dynamics, PowerBalance) {
  // d(T + V)/dt = -sum_j M_j thetadot_j - sum_k beta_k sdot_k^2 along the
  // motion, checked by central differences in time.
  std::mt19937 rng(17);
  const Parameters p = testing::AsymmetricParameters();
  for (int trial = 0; trial < 20; ++trial) {
    const Case c = MakeCase(rng, p);
    AffineLoads loads;
    LagrangeLoads(p, c.k, &loads);
    const Eigen::Vector3d qdd = loads.qddot0 + loads.qddot_gain * c.m;
    const auto energy = [&](double t) {
      Kinematics k;
      const Eigen::Vector3d q = c.s.q + c.s.qdot * t + 0.5 * qdd * t * t, qd = c.s.qdot + qdd * t;
      EvaluateKinematics(p, q, qd, &k, false);
      return KineticEnergy(p, k, qd) + PotentialEnergy(p, k);
    };
    // Random states are far from equilibrium (stiff springs, large
    // accelerations): Richardson-extrapolated central differences.
    const auto central = [&](double dt) { return (energy(dt) - energy(-dt)) / (2 * dt); };
    const double dt = 1e-5;
    const double de_dt = (4 * central(dt / 2) - central(dt)) / 3;
    // Random torques need not oppose the motion: this "dissipation" may be negative.
    const double dissipation = FrictionPower(c.k, c.m) + DampingPower(p, c.k);
    EXPECT_NEAR(de_dt, -dissipation, 1e-2 + 1e-6 * std::abs(dissipation)) << "trial " << trial;
  }
}

TEST(Dynamics, KineticEnergyIsHalfQdotAQdot) {
  std::mt19937 rng(23);
  const Parameters p = testing::AsymmetricParameters();
  const Case c = MakeCase(rng, p);
  const double t = KineticEnergy(p, c.k, c.s.qdot);
  EXPECT_NEAR(t, 0.5 * c.s.qdot.dot(MassMatrix(p, c.k) * c.s.qdot), 1e-10 * t);
}

}  // namespace
}  // namespace swingplate
