// The initial static equilibrium: residual at round-off, independent checks
// of the balance, and the mirror symmetry of the perfect-length design.
#include "solver/equilibrium.h"

#include <gtest/gtest.h>

#include <cmath>

#include "recording_sink.h"
#include "solver/dynamics.h"
#include "solver/simulation.h"
#include "test_scenarios.h"

namespace swingplate {
namespace {

using testing::kDeg;

TEST(Equilibrium, ResidualIsAtRoundOff) {
  for (const Parameters& p :
       {testing::AsymmetricParameters(),
        testing::PaperScenario(Preset::kAsPrinted, 5e7, 1e-4, 0.5).parameters,
        testing::PaperScenario(Preset::kAsPrinted, 6.5e8, -1e-4, 0.0).parameters}) {
    for (double phi1 : {-45.0, -30.0, -5.0, 0.0, 20.0}) {
      const Result<StaticEquilibrium> eq = SolveStaticEquilibrium(p, phi1 * kDeg);
      ASSERT_TRUE(eq.ok()) << eq.status().message();
      // Forces are ~3e4 N and moments ~3e4 N m: round-off is ~1e-11 of that.
      EXPECT_LT(eq->residual, 1e-6) << "phi1 " << phi1;
      EXPECT_LE(eq->iterations, 10);
    }
  }
}

TEST(Equilibrium, AccelerationsVanishWithoutTheHoldingForce) {
  // Independent check through the dynamics: at the equilibrium, at rest, the
  // accelerations equal exactly what the force F alone would cause.
  const Parameters p = testing::AsymmetricParameters();
  const Result<StaticEquilibrium> eq = SolveStaticEquilibrium(p, -30 * kDeg);
  ASSERT_TRUE(eq.ok());
  Kinematics k;
  EvaluateKinematics(p, Eigen::Vector3d(-30 * kDeg, eq->l1, eq->phi7), Eigen::Vector3d::Zero(), &k);
  const Eigen::Vector3d force_term = k.plate_com_jacobian.row(1).transpose() * eq->force;
  const Eigen::Vector3d residual = GeneralizedForces(p, k) + force_term;
  EXPECT_LT(residual.cwiseAbs().maxCoeff(), 1e-6);
}

TEST(Equilibrium, HoldingForceOfTheParallelogram) {
  // With perfect lengths the plate translates: virtual work about O1 gives
  // F L1 cos(phi1) = -(m4 L1 + sum m_k d_k) g sin(phi1) (springs barely matter).
  const Parameters p = PresetParameters(Preset::kAsPrinted);
  const Result<StaticEquilibrium> eq = SolveStaticEquilibrium(p, -30 * kDeg);
  ASSERT_TRUE(eq.ok());
  const double expected =
      -(p.plate_mass + 3 * 5.0 * 0.5 / eq->l1) * p.gravity * std::tan(-30 * kDeg);
  EXPECT_NEAR(eq->force / expected, -1.0, 1e-4);
  EXPECT_NEAR(eq->phi7, 0.0, 1e-4);
}

TEST(Equilibrium, MirrorSymmetryWithPerfectLengths) {
  // Dl = Db = 0: the plate hangs symmetrically below the middle member, so the
  // system is its own mirror image (y -> b1 + b2 - y, links 1 <-> 3, angles
  // change sign). Exactly: starting from the mirror image of the -30 deg
  // equilibrium, every quantity of link 1 is that of link 3 mirrored.
  const Scenario minus = testing::PaperScenario(Preset::kAsPrinted, 5e8, 0.0, 0.0);
  testing::RecordingSink a;
  const Result<Summary> ra = Simulate(minus, &a);
  ASSERT_TRUE(ra.ok());
  const SampleValues& start = a.samples.front();
  Scenario mirrored = minus;
  mirrored.initial.kind = InitialCondition::Kind::kExplicit;
  mirrored.initial.position =
      Eigen::Vector3d(-start[kPhi5], minus.parameters.links[2].length + start[kS3], -start[kPhi7]);
  testing::RecordingSink b;
  ASSERT_TRUE(Simulate(mirrored, &b).ok());
  ASSERT_GT(b.samples.size(), 1000u);
  // Round-off (1e-16 m in L) is amplified by the stiff member modes: the
  // images agree to ~1e-10 m in s and ~0.05 N in the forces (c s ~ 1e4 N).
  for (size_t i = 0; i < 1000; i += 10) {
    const SampleValues &x = a.samples[i], &y = b.samples[i];
    EXPECT_NEAR(y[kPhi1], -x[kPhi5], 1e-9) << i;
    EXPECT_NEAR(y[kPhi5], -x[kPhi1], 1e-9) << i;
    EXPECT_NEAR(y[kPhi7], -x[kPhi7], 1e-9) << i;
    EXPECT_NEAR(y[kS1], x[kS3], 1e-10) << i;
    EXPECT_NEAR(y[kN2], x[kN6], 0.05) << i;
    EXPECT_NEAR(y[kN4], x[kN4], 0.05) << i;
    EXPECT_NEAR(std::abs(y[kM1]), std::abs(x[kM5]), 1e-3) << i;
  }
  // The +30 deg equilibrium run pins link 1 (not link 3) at 30 deg: a mirror
  // up to the tiny difference of the two links' angles (~1e-5 rad).
  Scenario plus = minus;
  plus.initial.phi1_0 = 30 * kDeg;
  const Result<Summary> rb = Simulate(plus);
  ASSERT_TRUE(rb.ok() && rb->semicycle_complete);
  EXPECT_NEAR(ra->tau, rb->tau, 2e-4);
  EXPECT_NEAR(ra->delta_phi1, rb->delta_phi1, 5e-3);
  EXPECT_NEAR(ra->max_phi1_dot, rb->max_phi1_dot, 1e-4);
  EXPECT_NEAR(ra->force(kN2).max, rb->force(kN6).max, 1.0);
  EXPECT_NEAR(ra->force(kN4).max, rb->force(kN4).max, 1.0);
}

}  // namespace
}  // namespace swingplate
