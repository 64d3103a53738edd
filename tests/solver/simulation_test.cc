// The run loop: stop conditions, events, integrators, formulations,
// cancellation and validation.
#include "solver/simulation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "recording_sink.h"
#include "test_scenarios.h"

namespace swingplate {
namespace {

using testing::kDeg;
using testing::PaperScenario;

TEST(Simulation, FirstSemicycleEndsWherePhi1DotVanishes) {
  testing::RecordingSink sink;
  const Result<Summary> out = Simulate(PaperScenario(Preset::kAsPrinted, 5e8, 0.0, 0.0), &sink);
  ASSERT_TRUE(out.ok());
  ASSERT_TRUE(out->semicycle_complete);
  const auto& s = sink.samples;
  ASSERT_GE(s.size(), 3u);
  // Sample 0 is t = 0 at rest; the last sample is the first with phi1dot <= 0.
  EXPECT_EQ(s.front()[kTime], 0.0);
  EXPECT_EQ(s.front()[kPhi1Dot], 0.0);
  EXPECT_LE(s.back()[kPhi1Dot], 0.0);
  EXPECT_GT(s[s.size() - 2][kPhi1Dot], 0.0);
  EXPECT_DOUBLE_EQ(out->tau_last_step, s[s.size() - 2][kTime]);
  EXPECT_GT(out->tau, out->tau_last_step);
  EXPECT_LE(out->tau, s.back()[kTime]);
  // phi1(tau) is the turning point: at least as far out as either neighbour.
  EXPECT_GE(out->phi1_tau, s[s.size() - 2][kPhi1] - 1e-12);
  EXPECT_GE(out->phi1_tau, s.back()[kPhi1] - 1e-12);
  EXPECT_NEAR(out->delta_phi1, 100.0 * (30.0 - out->phi1_tau / kDeg) / 30.0, 1e-9);
  ASSERT_EQ(sink.events.empty(), false);
  bool saw_end = false;
  for (const Event& e : sink.events)
    saw_end |= e.kind == Event::Kind::kSemicycleEnd && e.time == out->tau;
  EXPECT_TRUE(saw_end);
}

TEST(Simulation, SeveralSemicyclesAlternateAndDecay) {
  Scenario s = PaperScenario(Preset::kAsPrinted, 2e8, 0.0, 0.0);
  s.stop.kind = StopCondition::Kind::kSemicycles;
  s.stop.semicycles = 3;
  const Result<Summary> out = Simulate(s);
  ASSERT_TRUE(out.ok());
  ASSERT_EQ(out->status, RunStatus::kOk) << out->message;
  ASSERT_EQ(out->semicycle_end_phi1.size(), 3u);
  double previous = -30 * kDeg;
  for (double phi : out->semicycle_end_phi1) {
    EXPECT_LT(phi * previous, 0.0);                // alternates sides
    EXPECT_LT(std::abs(phi), std::abs(previous));  // friction takes energy
    previous = phi;
  }
  EXPECT_NEAR(out->semicycle_end_times[1] - out->semicycle_end_times[0], out->tau, 0.02);
}

TEST(Simulation, FinalTimeStopsExactly) {
  Scenario s = PaperScenario(Preset::kAsPrinted, 2e8, 0.0, 0.0);
  s.stop.kind = StopCondition::Kind::kFinalTime;
  s.stop.final_time = 0.2505;
  testing::RecordingSink sink;
  const Result<Summary> out = Simulate(s, &sink);
  ASSERT_TRUE(out.ok());
  EXPECT_EQ(out->status, RunStatus::kOk);
  EXPECT_NEAR(sink.samples.back()[kTime], 0.2505, 1e-12);
  EXPECT_EQ(sink.samples.size(), 252u);  // 250 full steps, a half step, and t = 0
  EXPECT_FALSE(out->semicycle_complete);
}

TEST(Simulation, TimeLimitIsReported) {
  Scenario s = PaperScenario(Preset::kAsPrinted, 2e8, 0.0, 0.0);
  s.stop.max_time = 0.3;
  const Result<Summary> out = Simulate(s);
  ASSERT_TRUE(out.ok());
  EXPECT_EQ(out->status, RunStatus::kTimeLimit);
  EXPECT_NE(out->message.find("max_time_s"), std::string::npos);
}

// `rk4` with the adaptive integrator at the given tolerances.
Scenario AdaptiveOf(const Scenario& rk4, double relative_tolerance, double absolute_tolerance) {
  Scenario dp = rk4;
  dp.solver.integrator = IntegratorKind::kDormandPrince45;
  dp.solver.relative_tolerance = relative_tolerance;
  dp.solver.absolute_tolerance = absolute_tolerance;
  return dp;
}

TEST(Simulation, AdaptiveIntegratorAgreesWithRk4) {
  // Dl = +0.1 mm excites the 700-900 rad/s member modes, which RK4 at
  // h = 1e-3 damps numerically: compare with RK4 at h = 1e-4.
  Scenario rk4 = PaperScenario(Preset::kPaperReproduction, 5e8, 1e-4, 0.0);
  rk4.solver.step = 1e-4;
  const Result<Summary> a = Simulate(rk4), b = Simulate(AdaptiveOf(rk4, 1e-9, 1e-11));
  ASSERT_TRUE(a.ok() && b.ok());
  ASSERT_EQ(b->status, RunStatus::kOk) << b->message;
  EXPECT_NEAR(a->tau, b->tau, 2e-4);  // the root of phi1dot sits among friction sign flips
  EXPECT_NEAR(a->phi1_tau / kDeg, b->phi1_tau / kDeg, 2e-4);
  EXPECT_NEAR(a->max_phi1_dot, b->max_phi1_dot, 1e-5);
  EXPECT_NEAR(a->force(kN2).max, b->force(kN2).max, 0.01 * a->force(kN2).max);
  EXPECT_GT(b->stats.steps, 100);
}

TEST(Simulation, AdaptiveStepBelowMinStepIsNonConvergenceNotARejectedStep) {
  // A tolerance below round-off, which no step meets: every attempt is
  // rejected, and the run must end with non-convergence at min_step instead
  // of taking the last rejected step as if it had passed the error test.
  Scenario dp = AdaptiveOf(PaperScenario(Preset::kPaperReproduction, 5e8, 1e-4, 0.0), 1e-17, 1e-19);
  dp.solver.min_step = 1e-4;
  const Result<Summary> out = Simulate(dp);
  ASSERT_TRUE(out.ok());
  EXPECT_EQ(out->status, RunStatus::kNonConvergence);
  EXPECT_NE(out->message.find("min_step"), std::string::npos) << out->message;
  EXPECT_GT(out->stats.rejected_steps, 0);
  EXPECT_LT(out->stats.final_time, 1e-3);
}

TEST(Simulation, AdaptiveStepsOverFrictionSignSwitchesAndStaysAccurate) {
  // From rest every friction sign switches from 0 at t = 0, and near tau
  // phi1dot's sign switches: the torques jump (eq 11), so no step size meets
  // a tight tolerance there. DP45 takes one min_step step over each switch
  // (counted) and keeps its accuracy elsewhere: against RK4 at h = 1e-5.
  Scenario rk4 = PaperScenario(Preset::kPaperReproduction, 5e8, 0.0, 0.0);
  rk4.solver.step = 1e-5;
  Scenario dp = AdaptiveOf(rk4, 1e-11, 1e-13);
  dp.solver.step = 1e-4;  // DP45's first step
  const Result<Summary> a = Simulate(rk4), b = Simulate(dp);
  ASSERT_TRUE(a.ok() && b.ok());
  ASSERT_EQ(b->status, RunStatus::kOk) << b->message;
  EXPECT_GE(b->stats.switch_steps, 1);
  EXPECT_LT(b->stats.switch_steps, 20);
  EXPECT_NEAR(a->phi1_tau / kDeg, b->phi1_tau / kDeg, 1e-6);
  EXPECT_NEAR(a->max_phi1_dot, b->max_phi1_dot,
              1e-6);  // the largest sample: depends on where steps land
  // The counter is the adaptive integrator's; RK4 steps over switches as the paper does.
  EXPECT_EQ(a->stats.switch_steps, 0);
}

TEST(Simulation, NewtonEulerFormulationGivesTheSameRun) {
  Scenario lagrange = PaperScenario(Preset::kPaperReproduction, 5e8, 1e-4, 0.5);
  Scenario newton_euler = lagrange;
  newton_euler.solver.formulation = DynamicsFormulation::kNewtonEuler;
  newton_euler.solver.friction_method = FrictionMethod::kNewton;
  const Result<Summary> a = Simulate(lagrange), b = Simulate(newton_euler);
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_NEAR(a->phi1_tau, b->phi1_tau, 1e-9);
  EXPECT_NEAR(a->force(kN2).max, b->force(kN2).max, 1e-4);
  EXPECT_NEAR(a->force(kT3).min, b->force(kT3).min, 1e-4);
}

TEST(Simulation, CancelStopsTheRun) {
  struct StopAt100 : testing::RecordingSink {
    bool ShouldStop() override { return samples.size() >= 100; }
  } sink;
  const Result<Summary> out = Simulate(PaperScenario(Preset::kAsPrinted, 5e8, 0.0, 0.0), &sink);
  ASSERT_TRUE(out.ok());
  EXPECT_EQ(out->status, RunStatus::kCancelled);
  EXPECT_EQ(sink.samples.size(), 100u);
}

TEST(Simulation, ExplicitInitialState) {
  Scenario s = PaperScenario(Preset::kAsPrinted, 5e8, 0.0, 0.0);
  const Result<InitialState> eq = ComputeInitialState(s);
  ASSERT_TRUE(eq.ok());
  Scenario explicit_state = s;
  explicit_state.initial.kind = InitialCondition::Kind::kExplicit;
  explicit_state.initial.position = eq->position;
  const Result<Summary> a = Simulate(s), b = Simulate(explicit_state);
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_EQ(a->phi1_tau, b->phi1_tau);  // the same run, bit for bit
}

TEST(Simulation, EquilibriumStartWithAPush) {
  // The equilibrium fixes the position; a velocity given with it starts the
  // swing with a push: the same run as the explicit state at that position
  // and velocity, and (more energy) a wider, faster swing than from rest.
  const Scenario rest = PaperScenario(Preset::kAsPrinted, 5e8, 0.0, 0.0);
  Scenario pushed = rest;
  pushed.initial.velocity = Vector3(0.3, 0.0, 0.0);  // towards the bottom [rad/s]
  const Result<InitialState> eq = ComputeInitialState(pushed);
  ASSERT_TRUE(eq.ok());
  EXPECT_EQ(eq->velocity, pushed.initial.velocity);
  Scenario explicit_state = pushed;
  explicit_state.initial.kind = InitialCondition::Kind::kExplicit;
  explicit_state.initial.position = eq->position;
  const Result<Summary> a = Simulate(pushed), b = Simulate(explicit_state), r = Simulate(rest);
  ASSERT_TRUE(a.ok() && b.ok() && r.ok());
  ASSERT_EQ(a->status, RunStatus::kOk) << a->message;
  EXPECT_EQ(a->phi1_tau, b->phi1_tau);               // bit for bit
  EXPECT_GT(a->phi1_tau, r->phi1_tau + 0.1 * kDeg);  // 23.96 vs 23.42 deg
  EXPECT_GT(a->max_phi1_dot, r->max_phi1_dot);
}

TEST(Simulation, MemberVibrationAtTheStartIsNotTheEndOfTheSwing) {
  // Dl = -0.1 mm, c = 6.5e8 (Figure 4, curve 2's last point): with steps that
  // resolve the members' vibration, phi1dot crosses zero within the first
  // 0.1 ms around the swing's still tiny rate. That is neither the end of
  // the semicycle nor a stop before the bottom: every step size and DP45
  // give the paper-step result (Delta phi1 = 50.81 %), converged.
  const Scenario paper_step = PaperScenario(Preset::kPaperReproduction, 6.5e8, -1e-4, 0.0);
  const Result<Summary> reference = Simulate(paper_step);
  ASSERT_TRUE(reference.ok());
  ASSERT_EQ(reference->status, RunStatus::kOk) << reference->message;
  for (double h : {1e-4, 1e-5}) {
    Scenario fine = paper_step;
    fine.solver.step = h;
    const Result<Summary> out = Simulate(fine);
    ASSERT_TRUE(out.ok());
    ASSERT_EQ(out->status, RunStatus::kOk) << "h = " << h << ": " << out->message;
    EXPECT_NEAR(out->delta_phi1, reference->delta_phi1, 1e-3) << "h = " << h;
    EXPECT_GT(out->tau, 1.0) << "h = " << h;
  }
  const Result<Summary> adaptive = Simulate(AdaptiveOf(paper_step, 1e-8, 1e-10));
  ASSERT_TRUE(adaptive.ok());
  ASSERT_EQ(adaptive->status, RunStatus::kOk) << adaptive->message;
  EXPECT_NEAR(adaptive->delta_phi1, reference->delta_phi1, 1e-3);
}

TEST(Simulation, DeterministicBitForBit) {
  testing::RecordingSink a, b;
  const Scenario s = PaperScenario(Preset::kPaperReproduction, 5e8, -1e-4, 0.5, 0.01);
  ASSERT_TRUE(Simulate(s, &a).ok());
  ASSERT_TRUE(Simulate(s, &b).ok());
  ASSERT_EQ(a.samples.size(), b.samples.size());
  for (size_t i = 0; i < a.samples.size(); ++i) ASSERT_EQ(a.samples[i], b.samples[i]) << i;
}

// A sink that does not need phi3 and phi5 gets the same run: the link angles
// only feed the samples, never the dynamics (which use their sines and rates).
TEST(Simulation, SkippingTheLinkAnglesChangesNothingElse) {
  struct NoAngles : testing::RecordingSink {
    bool NeedsLinkAngles() const override { return false; }
  } lean;
  testing::RecordingSink full;
  const Scenario s = PaperScenario(Preset::kPaperReproduction, 5e8, 1e-4, 0.0, 0.1);
  const Result<Summary> a = Simulate(s, &full);
  const Result<Summary> b = Simulate(s, &lean);
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_EQ(a->tau, b->tau);
  EXPECT_EQ(a->phi1_tau, b->phi1_tau);
  EXPECT_EQ(a->forces[kN2 - kForceChannelFirst].max, b->forces[kN2 - kForceChannelFirst].max);
  EXPECT_EQ(a->members[0].oscillation_end_time, b->members[0].oscillation_end_time);
  ASSERT_EQ(full.samples.size(), lean.samples.size());
  for (size_t i = 0; i < full.samples.size(); ++i) {
    SampleValues expected = full.samples[i];
    EXPECT_NE(expected[kPhi3], 0.0);
    expected[kPhi3] = expected[kPhi5] = 0.0;
    ASSERT_EQ(lean.samples[i], expected) << i;
  }
}

TEST(Simulation, InvalidScenariosNameTheField) {
  struct Case {
    void (*mutate)(Scenario*);
    const char* field;
  };
  const Case cases[] = {
      {[](Scenario* s) { s->parameters.links[1].mass = std::numeric_limits<double>::quiet_NaN(); },
       "model.link2.mass_kg"},
      {[](Scenario* s) { s->parameters.plate_mass = -1; }, "model.plate.mass_kg"},
      {[](Scenario* s) { s->parameters.links[0].length = 0; }, "model.link1.length_m"},
      {[](Scenario* s) { s->parameters.links[2].com_distance = 2.0; },
       "model.link3.com_distance_m"},
      {[](Scenario* s) { s->parameters.links[0].stiffness = 0; }, "model.link1.stiffness_n_per_m"},
      {[](Scenario* s) { s->parameters.hinges[3].friction_torque = -5; },
       "model.hinge4.friction_torque_nm"},
      {[](Scenario* s) {
         s->parameters.b1 = -1.5;
         s->parameters.b2 = 1.0;
       },
       "model.plate.b2_m"},
      {[](Scenario* s) { s->solver.step = 0; }, "solver.step_s"},
      {[](Scenario* s) { s->solver.step = -1e-3; }, "solver.step_s"},
      {[](Scenario* s) { s->solver.friction_tolerance = 0; }, "solver.friction_tolerance_nm"},
      {[](Scenario* s) { s->initial.phi1_0 = 95 * kDeg; }, "initial.equilibrium.phi1_deg"},
      {[](Scenario* s) {
         s->stop.kind = StopCondition::Kind::kFinalTime;
         s->stop.final_time = -1;
       },
       "stop.final_time_s"},
  };
  for (const Case& c : cases) {
    Scenario s = PaperScenario(Preset::kAsPrinted, 5e8, 0.0, 0.0);
    c.mutate(&s);
    const Result<Summary> out = Simulate(s);
    ASSERT_FALSE(out.ok()) << c.field;
    EXPECT_EQ(out.status().code(), StatusCode::kInvalidArgument);
    EXPECT_EQ(out.status().field(), c.field);
    EXPECT_NE(out.status().message().find(c.field), std::string::npos);
  }
  EXPECT_FALSE(ParsePreset("paper").ok());
  EXPECT_EQ(ParsePreset("paper").status().field(), "preset");
}

}  // namespace
}  // namespace swingplate
