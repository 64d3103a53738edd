// The implicit friction system (eqs 11-14): both methods agree, the paper's
// fixed-point iteration converges over the paper's parameter ranges, and
// locking is detected and reported.
#include "solver/friction.h"

#include <gtest/gtest.h>

#include "recording_sink.h"
#include "solver/simulation.h"
#include "test_scenarios.h"

namespace swingplate {
namespace {

using testing::PaperScenario;

// States along a real trajectory, where the friction system is solved in practice.
std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> TrajectoryStates(const Scenario& s,
                                                                          int every) {
  testing::RecordingSink sink;
  EXPECT_TRUE(Simulate(s, &sink).ok());
  std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> states;
  for (size_t i = 1; i < sink.samples.size(); i += static_cast<size_t>(every)) {
    const SampleValues& v = sink.samples[i];
    states.emplace_back(Eigen::Vector3d(v[kPhi1], v[kL1], v[kPhi7]),
                        Eigen::Vector3d(v[kPhi1Dot], v[kL1Dot], v[kPhi7Dot]));
  }
  return states;
}

// The affine loads and friction signs at one state (what every solve needs).
struct SolveInputs {
  AffineLoads loads;
  Vector6 signs;
};
SolveInputs InputsAt(const Parameters& p, const Eigen::Vector3d& q, const Eigen::Vector3d& qd) {
  Kinematics k;
  EvaluateKinematics(p, q, qd, &k, false);
  SolveInputs in;
  LagrangeLoads(p, k, &in.loads);
  in.signs = FrictionSigns(k.theta_rate);
  return in;
}

TEST(Friction, FixedPointAndNewtonGiveTheSameTorques) {
  for (double r : {0.025, 0.05}) {
    for (double dl : {-1e-4, 0.0, 1e-4}) {
      Scenario s = PaperScenario(Preset::kPaperReproduction, 3e8, dl, 0.5, 0.1, r);
      const Parameters& p = s.parameters;
      const FrictionLaw law = FrictionLaw::FromParameters(p);
      const FrictionSolver fixed_point(law, FrictionMethod::kFixedPoint, 1e-12, 200);
      const FrictionSolver newton(law, FrictionMethod::kNewton, 1e-12, 50);
      int compared = 0;
      for (const auto& [q, qd] : TrajectoryStates(s, 37)) {
        const auto [loads, signs] = InputsAt(p, q, qd);
        FrictionSolution a, b;
        fixed_point.Solve(loads, signs, law.torque, &a);
        newton.Solve(loads, signs, law.torque, &b);
        ASSERT_EQ(a.outcome, FrictionOutcome::kConverged);
        ASSERT_EQ(b.outcome, FrictionOutcome::kConverged);
        EXPECT_LT((a.torques - b.torques).cwiseAbs().maxCoeff(), 1e-10)
            << "r " << r << " dl " << dl;
        EXPECT_LE(b.iterations, 6);  // quadratic convergence
        // The solution satisfies eq 11 itself.
        EXPECT_LT((fixed_point.Map(loads, signs, b.torques) - b.torques).cwiseAbs().maxCoeff(),
                  1e-10);
        ++compared;
      }
      EXPECT_GT(compared, 20);
    }
  }
}

// The intermediate Runge-Kutta stages skip the hinge forces: the torques and
// the iteration are exactly those of a full solve, and the forces are NaN
// (never a stale value that looks valid).
TEST(Friction, SolvingWithoutForcesChangesOnlyTheForces) {
  Scenario s = PaperScenario(Preset::kPaperReproduction, 5e8, 1e-4, 0.0, 0.1, 0.025);
  const Parameters& p = s.parameters;
  const FrictionLaw law = FrictionLaw::FromParameters(p);
  const FrictionSolver solver(law, FrictionMethod::kFixedPoint, 1e-9, 200);
  int compared = 0;
  for (const auto& [q, qd] : TrajectoryStates(s, 41)) {
    const auto [loads, signs] = InputsAt(p, q, qd);
    FrictionSolution full, torques_only;
    solver.Solve(loads, signs, law.torque, &full);
    solver.Solve(loads, signs, law.torque, &torques_only, /*with_forces=*/false);
    ASSERT_EQ(full.outcome, FrictionOutcome::kConverged);
    ASSERT_EQ(torques_only.outcome, FrictionOutcome::kConverged);
    EXPECT_EQ(full.torques, torques_only.torques);
    EXPECT_EQ(full.iterations, torques_only.iterations);
    EXPECT_TRUE(full.forces.allFinite());
    EXPECT_TRUE(torques_only.forces.array().isNaN().all());
    // The full solve's forces are the reactions at its torques (eq 14).
    const Vector12 reactions = loads.force0 + loads.force_gain * full.torques;
    EXPECT_LT((full.forces - reactions).cwiseAbs().maxCoeff(),
              1e-9 * reactions.cwiseAbs().maxCoeff());
    ++compared;
  }
  EXPECT_GT(compared, 20);
}

TEST(Friction, TorqueOpposesRelativeRotationAndHasEq11Magnitude) {
  Scenario s = PaperScenario(Preset::kPaperReproduction, 5e8, 1e-4, 0.0, 0.1, 0.05, 100.0);
  testing::RecordingSink sink;
  ASSERT_TRUE(Simulate(s, &sink).ok());
  Kinematics k;
  for (size_t i = 1; i < sink.samples.size(); i += 50) {
    const SampleValues& v = sink.samples[i];
    EvaluateKinematics(s.parameters, Eigen::Vector3d(v[kPhi1], v[kL1], v[kPhi7]),
                       Eigen::Vector3d(v[kPhi1Dot], v[kL1Dot], v[kPhi7Dot]), &k, false);
    for (int j = 0; j < 6; ++j) {
      const double magnitude = 0.05 * std::hypot(v[kN1 + j], v[kT1 + j]) + 100.0;
      EXPECT_NEAR(std::abs(v[kM1 + j]), magnitude, 1e-6);
      EXPECT_GE(v[kM1 + j] * k.theta_rate[j], 0.0) << "M_j has the sign of thetadot_j (eq 11)";
    }
  }
}

TEST(Friction, FixedPointConvergesOverThePapersParameterRanges) {
  // Figure 4's five curves over the stiffness range, both friction radii, both
  // friction terms, high and low damping: every evaluation converges.
  const double curves[5][2] = {{0, 0}, {-1e-4, 0}, {-1e-4, 0.5}, {1e-4, 0.5}, {1e-4, 0}};
  for (double c : {5e7, 3e8, 6.5e8}) {
    for (const auto& curve : curves) {
      for (double r : {0.025, 0.05}) {
        for (double m0 : {0.0, 100.0}) {
          for (double d : {0.005, 0.3}) {
            const Scenario s =
                PaperScenario(Preset::kPaperReproduction, c, curve[0], curve[1], d, r, m0);
            const Result<Summary> out = Simulate(s);
            ASSERT_TRUE(out.ok());
            // Locking here can only be reading 5 (the plate stopping early),
            // never a failed friction solve.
            EXPECT_NE(out->status, RunStatus::kNonConvergence) << out->message;
            if (out->status == RunStatus::kFrictionLocking) {
              EXPECT_NE(out->message.find("before reaching the bottom"), std::string::npos)
                  << out->message;
              EXPECT_EQ(r, 0.05);
            }
            EXPECT_LE(out->stats.max_friction_iterations, 15);
          }
        }
      }
    }
  }
}

TEST(Friction, StickingWithChatterIsReportedAsLocking) {
  // r = 0.05 m, Dl = +0.1 mm, Db = 0.5 m, c = 5.75e8: the plate comes to rest
  // at about -2.3 deg; phi1dot creeps near zero while the signs chatter.
  const Result<Summary> out =
      Simulate(PaperScenario(Preset::kPaperReproduction, 5.75e8, 1e-4, 0.5, 0.1, 0.05));
  ASSERT_TRUE(out.ok());
  EXPECT_EQ(out->status, RunStatus::kFrictionLocking) << out->message;
  EXPECT_NEAR(out->phi1_tau / testing::kDeg, -2.33, 0.05);
  EXPECT_LT(out->failure_time, 1.3);  // detected within ~50 ms of coming to rest
  EXPECT_NE(out->message.find("sticks"), std::string::npos) << out->message;
}

TEST(Friction, StoppingBeforeTheBottomIsReportedAsLocking) {
  // docs/model.md reading 5: r = 0.05 m, Dl != 0, high stiffness.
  const Result<Summary> out =
      Simulate(PaperScenario(Preset::kPaperReproduction, 6.5e8, 1e-4, 0.0, 0.1, 0.05));
  ASSERT_TRUE(out.ok());
  EXPECT_EQ(out->status, RunStatus::kFrictionLocking);
  EXPECT_LT(out->phi1_tau, 0.0);  // stopped on the starting side
  EXPECT_NE(out->message.find("before reaching the bottom"), std::string::npos) << out->message;
}

TEST(Friction, NoUniqueSolutionIsReportedAsLocking) {
  // With huge friction radii the map of eq 11 is no contraction: the system
  // has no or several solutions. The run must say so, never return a result.
  for (FrictionMethod method : {FrictionMethod::kFixedPoint, FrictionMethod::kNewton}) {
    Scenario s = PaperScenario(Preset::kAsPrinted, 5e8, 0.0, 0.0, 0.1, 1.5);
    s.solver.friction_method = method;
    testing::RecordingSink sink;
    const Result<Summary> out = Simulate(s, &sink);
    ASSERT_TRUE(out.ok());
    EXPECT_EQ(out->status, RunStatus::kFrictionLocking) << out->message;
    EXPECT_FALSE(out->semicycle_complete);
    ASSERT_FALSE(sink.events.empty());
    EXPECT_EQ(sink.events.back().kind, Event::Kind::kFrictionLocking);
  }
}

TEST(Friction, IterationCapIsReportedAsNonConvergence) {
  Scenario s = PaperScenario(Preset::kAsPrinted, 5e8, 0.0, 0.0, 0.1, 0.05);
  s.solver.friction_max_iterations = 1;
  s.solver.friction_tolerance = 1e-12;
  const Result<Summary> out = Simulate(s);
  ASSERT_TRUE(out.ok());
  EXPECT_EQ(out->status, RunStatus::kNonConvergence);
  EXPECT_NE(out->message.find("did not converge"), std::string::npos) << out->message;
}

}  // namespace
}  // namespace swingplate
