// The selectable friction laws (docs/model.md "Friction laws"): the shape of
// the regularised law, the analytic limit of rigid members with pure preload
// friction (docs/model.md "An analytic limit"), and the regularised law
// tending to the paper's eq 11 as the stiction velocity goes to zero.
#include <gtest/gtest.h>

#include <cmath>

#include "solver/friction.h"
#include "solver/simulation.h"
#include "test_scenarios.h"

namespace swingplate {
namespace {

using testing::kDeg;
using testing::PaperScenario;

FrictionLawParameters Regularised(double static_ratio, double vs, double vt) {
  FrictionLawParameters f;
  f.kind = FrictionLawKind::kRegularised;
  f.static_ratio = static_ratio;
  f.stiction_velocity = vs;
  f.transition_velocity = vt;
  return f;
}

TEST(RegularisedLaw, OddContinuousWithStaticPeakAndDynamicTail) {
  const FrictionLawParameters f = Regularised(1.4, 1e-3, 2.5e-3);
  EXPECT_EQ(RegularisedFactor(f, 0.0), 0.0);
  for (double v : {1e-5, 3e-4, 1e-3, 1.7e-3, 2.5e-3, 1.0})
    EXPECT_DOUBLE_EQ(RegularisedFactor(f, -v), -RegularisedFactor(f, v)) << v;
  EXPECT_DOUBLE_EQ(RegularisedFactor(f, 1e-3), 1.4);  // the static peak at v_s
  EXPECT_DOUBLE_EQ(RegularisedFactor(f, 2.5e-3), 1.0);
  EXPECT_DOUBLE_EQ(RegularisedFactor(f, 10.0), 1.0);  // dynamic beyond v_t
  // Continuous at the band edges, monotone rising inside the stiction band.
  const double e = 1e-12;
  EXPECT_NEAR(RegularisedFactor(f, 1e-3 - e), RegularisedFactor(f, 1e-3 + e), 1e-8);
  EXPECT_NEAR(RegularisedFactor(f, 2.5e-3 - e), RegularisedFactor(f, 2.5e-3 + e), 1e-8);
  double previous = -2.0;
  for (int i = -100; i <= 100; ++i) {
    const double g = RegularisedFactor(f, 1e-5 * i);
    EXPECT_GT(g, previous) << i;
    previous = g;
  }
}

// A parallelogram pendulum (Dl = Db = 0) with rigid members, r = 0 and preload
// torques M0: every hinge turns by the swing angle, so between the turning
// points A and A' (docs/model.md "An analytic limit")
//   g (m4 l1 + sum_k m_k d_k) (cos A' - cos A) = 6 M0 (A + A').
double AnalyticAmplitude(const Parameters& p, double a, double m0) {
  const double gk = testing::PendulumMoment(p);
  double b = a;  // Newton on f(b) = g K (cos b - cos a) - 6 m0 (a + b) from b = a
  for (int i = 0; i < 50; ++i) {
    const double f = gk * (std::cos(b) - std::cos(a)) - 6.0 * m0 * (a + b);
    const double df = -gk * std::sin(b) - 6.0 * m0;
    b -= f / df;
  }
  return b;
}

Scenario RigidPreloadScenario(double m0) {
  Scenario s;
  s.parameters = testing::PreloadParameters(m0);
  for (LinkParameters& l : s.parameters.links) {
    l.stiffness = 5e10;  // s_k ~ 2e-7 m: the spring energy is ~1e-3 J of ~600 J
    l.viscosity = ViscosityFromDampingFactor(0.1, l.stiffness, s.parameters.plate_mass);
  }
  // DP45 at a tight tolerance: no numerical damping in the comparison.
  s.solver.integrator = IntegratorKind::kDormandPrince45;
  s.solver.relative_tolerance = 1e-10;
  s.solver.absolute_tolerance = 1e-12;
  s.solver.step = 1e-5;
  s.solver.max_step = 1e-3;
  return s;
}

TEST(AnalyticLimit, RigidParallelogramWithPreloadFrictionMatchesEnergyBalance) {
  const Scenario s = RigidPreloadScenario(100.0);
  const Result<Summary> run = Simulate(s);
  ASSERT_TRUE(run.ok()) << run.status().message();
  ASSERT_EQ(run->status, RunStatus::kOk) << run->message;
  const double a = 30.0 * kDeg;
  const double expected = AnalyticAmplitude(s.parameters, a, 100.0);
  // Tolerance 2e-4 deg: the members' spring energy and dashpot work, the
  // plate's residual rotation and the integrator's error are neglected by the
  // formula (measured together: 4e-6 deg at c = 5e10); the link masses'
  // correction (0.006 deg) is thirty times the tolerance.
  EXPECT_NEAR(std::abs(run->phi1_tau) / kDeg, expected / kDeg, 2e-4);
  Parameters point_mass = s.parameters;
  for (LinkParameters& l : point_mass.links) l.mass = 1e-12;
  EXPECT_GT(std::abs(AnalyticAmplitude(point_mass, a, 100.0) - expected) / kDeg, 5e-3)
      << "the link-mass correction must be resolved by the tolerance";
  // The point-mass figure: A' = 27.56 deg for m4 = 3000 kg alone.
  point_mass.plate_mass = 3000.0;
  EXPECT_NEAR(AnalyticAmplitude(point_mass, a, 100.0) / kDeg, 27.56, 0.005);
}

TEST(AnalyticLimit, RegularisedLawWithSmallBandAgrees) {
  Scenario s = RigidPreloadScenario(100.0);
  s.parameters.friction_law = Regularised(1.0, 1e-5, 1.5e-5);
  const Result<Summary> run = Simulate(s);
  ASSERT_TRUE(run.ok()) << run.status().message();
  ASSERT_EQ(run->status, RunStatus::kOk) << run->message;
  const double expected = AnalyticAmplitude(s.parameters, 30.0 * kDeg, 100.0);
  EXPECT_NEAR(std::abs(run->phi1_tau) / kDeg, expected / kDeg, 2e-4);
}

// The paper's item 1 (phi1(tau) = 23.4249 deg) and item 3 at D = 0.1
// (14.5712 deg, max phi1dot 1.2068 rad/s) under the regularised law: the
// difference to eq 11 shrinks with v_s, and at v_s = 1e-4 rad/s both are
// within the paper's tolerances (docs/model.md "Expected agreement").
TEST(RegularisedLaw, TendsToThePapersLawAsTheStictionVelocityVanishes) {
  struct Item {
    double delta_l, phi1_deg, max_rate;
  };
  for (const Item& item : {Item{0.0, 23.4249, -1.0}, Item{1e-4, 14.5712, 1.2068}}) {
    Scenario s = PaperScenario(Preset::kPaperReproduction, 5e8, item.delta_l, 0.0);
    const Result<Summary> paper = Simulate(s);
    ASSERT_TRUE(paper.ok() && paper->status == RunStatus::kOk);
    // Measured: 6e-5, 1e-6, 0 deg (item 1) and 1.7e-4, 5e-5, 1e-6 deg (item 3).
    double previous_gap = 1e9;
    for (double vs : {1e-2, 1e-3, 1e-4}) {
      s.parameters.friction_law = Regularised(1.0, vs, 1.5 * vs);
      const Result<Summary> reg = Simulate(s);
      ASSERT_TRUE(reg.ok());
      ASSERT_EQ(reg->status, RunStatus::kOk) << reg->message;
      const double gap = std::abs(reg->phi1_tau - paper->phi1_tau) / kDeg;
      EXPECT_LE(gap, previous_gap) << "v_s " << vs;
      previous_gap = gap;
      if (vs == 1e-4) {
        EXPECT_NEAR(reg->phi1_tau / kDeg, item.phi1_deg, 0.002);
        EXPECT_NEAR(reg->tau_last_step, paper->tau_last_step, 1e-3 + 1e-9);
        if (item.max_rate > 0) {
          EXPECT_NEAR(reg->max_phi1_dot, item.max_rate, 1e-4);
        }
      }
    }
  }
}

}  // namespace
}  // namespace swingplate
