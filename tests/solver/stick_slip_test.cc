// Runs that go on to rest (docs/model.md "Stick-slip"): the stick-slip law
// comes to rest where the static friction holds the plate and slips on where
// it cannot; the summary lists every semicycle with its dissipated energies;
// T + V + W = E(0) holds over the whole run, the sticking included.
#include <gtest/gtest.h>

#include <cmath>

#include "recording_sink.h"
#include "solver/simulation.h"
#include "solver/work_bound.h"
#include "test_scenarios.h"

namespace swingplate {
namespace {

using testing::kDeg;

// The parallelogram of docs/model.md "An analytic limit": r = 0, preload M0
// in every hinge, the paper's RK4 at h = 1e-3.
Scenario PreloadScenario(FrictionLawKind law, double m0, double static_ratio) {
  Scenario s;
  s.parameters = testing::PreloadParameters(m0);
  s.parameters.friction_law.kind = law;
  s.parameters.friction_law.static_ratio = static_ratio;
  s.stop.kind = StopCondition::Kind::kAtRest;
  s.stop.max_time = 60.0;
  return s;
}

using testing::PendulumMoment;

TEST(StickSlip, EnoughPreloadComesToRestWhereTheStaticFrictionHolds) {
  const double m0 = 100.0, rho = 1.2;
  const Scenario s = PreloadScenario(FrictionLawKind::kStickSlip, m0, rho);
  const Result<Summary> r = Simulate(s);
  ASSERT_TRUE(r.ok());
  ASSERT_EQ(r->status, RunStatus::kOk) << r->message;
  ASSERT_TRUE(r->rest.at_rest);
  const double gk = PendulumMoment(s.parameters), hold = 6.0 * rho * m0;
  // At rest the gravity torque is below the static capacity 6 rho M0 ...
  EXPECT_LT(gk * std::sin(std::abs(r->rest.phi1)), hold);
  EXPECT_GT(r->rest.holding_margin, 0.0);
  EXPECT_NEAR(r->rest.static_capacity, hold, 1e-6 * hold);
  EXPECT_NEAR(r->rest.driving_torque, gk * std::sin(std::abs(r->rest.phi1)), 1e-3 * hold);
  // ... and at every earlier reversal it was above: the plate slipped on.
  ASSERT_GE(r->semicycles.size(), 5u);
  for (const SemicycleRecord& c : r->semicycles) {
    if (c.end_time >= r->rest.time) break;
    EXPECT_GT(gk * std::sin(std::abs(c.end_phi1)), hold) << "t " << c.end_time;
  }
  // Every semicycle dissipates 6 M0 (A + A') in the hinges (the analytic
  // limit's balance, now semicycle by semicycle).
  double previous = std::abs(s.initial.phi1_0);
  for (const SemicycleRecord& c : r->semicycles) {
    const double amplitude = std::abs(c.end_phi1);
    EXPECT_LT(amplitude, previous);
    EXPECT_NEAR(c.friction_work, 6.0 * m0 * (previous + amplitude), 2e-3 * c.friction_work)
        << "t " << c.end_time;
    EXPECT_GE(c.damping_work, 0.0);
    previous = amplitude;
  }
}

TEST(StickSlip, LittleFrictionSwingsManySemicyclesWithDecreasingAmplitude) {
  Scenario s = PreloadScenario(FrictionLawKind::kStickSlip, 5.0, 1.2);
  s.stop.kind = StopCondition::Kind::kSemicycles;
  s.stop.semicycles = 20;
  const Result<Summary> r = Simulate(s);
  ASSERT_TRUE(r.ok());
  ASSERT_EQ(r->status, RunStatus::kOk) << r->message;
  EXPECT_FALSE(r->rest.at_rest);
  ASSERT_EQ(r->semicycles.size(), 20u);
  EXPECT_EQ(r->semicycle_count, 20);
  for (size_t i = 1; i < r->semicycles.size(); ++i) {
    EXPECT_LT(std::abs(r->semicycles[i].end_phi1), std::abs(r->semicycles[i - 1].end_phi1)) << i;
    EXPECT_LT(r->semicycles[i].end_phi1 * r->semicycles[i - 1].end_phi1, 0.0) << "alternates";
  }
}

// The paper's default (r = 0.025 m, M0 = 0, D = 0.1), which under eq 11 ends
// in friction locking at ~5.1 s: stick-slip brings it to rest, and the energy
// that was there at t = 0 is all accounted for.
TEST(StickSlip, PaperDefaultComesToRestWithTheEnergyBalanced) {
  Scenario s = testing::PaperScenario(Preset::kAsPrinted, 5e8, 0.0, 0.0);
  s.parameters.friction_law.kind = FrictionLawKind::kStickSlip;
  s.stop.kind = StopCondition::Kind::kAtRest;
  s.stop.max_time = 100.0;
  testing::RecordingSink sink;
  const Result<Summary> r = Simulate(s, &sink);
  ASSERT_TRUE(r.ok());
  ASSERT_EQ(r->status, RunStatus::kOk) << r->message;
  ASSERT_TRUE(r->rest.at_rest);
  EXPECT_GT(r->rest.holding_margin, 0.0);
  const SampleValues& first = sink.samples.front();
  const SampleValues& last = sink.samples.back();
  const double e0 = first[kKineticEnergy] + first[kPotentialEnergy];
  const double dissipated = last[kFrictionWork] + last[kDampingWork];
  // After sticking T = 0: what the members still carried (absorbed) joins W.
  EXPECT_NEAR(last[kKineticEnergy], r->rest.absorbed_energy, 1e-12 + 1e-9 * dissipated);
  const double balance = last[kPotentialEnergy] + dissipated + r->rest.absorbed_energy - e0;
  // RK4 at h = 1e-3: the balance error grows with the run; measured 0.06 J of
  // ~3900 J dissipated (1.6e-5). Tolerance 1e-4 of the dissipated energy.
  EXPECT_LT(std::abs(balance), 1e-4 * dissipated);
  EXPECT_LT(r->stats.energy_balance_error, 1e-4 * dissipated);
  // The semicycles' energies add up to the run's, up to the final stretch.
  double listed = 0.0;
  for (const SemicycleRecord& c : r->semicycles) listed += c.friction_work + c.damping_work;
  EXPECT_LE(listed, dissipated * (1 + 1e-12));
  EXPECT_GT(listed, 0.9 * dissipated);
}

TEST(StickSlip, RegularisedLawComesToRestInsideTheStictionBand) {
  Scenario s = PreloadScenario(FrictionLawKind::kRegularised, 100.0, 1.2);
  s.parameters.friction_law.stiction_velocity = 1e-3;
  s.parameters.friction_law.transition_velocity = 1.5e-3;
  const Result<Summary> r = Simulate(s);
  ASSERT_TRUE(r.ok());
  ASSERT_EQ(r->status, RunStatus::kOk) << r->message;
  ASSERT_TRUE(r->rest.at_rest);
  // Creeping, not stuck: at an angle the static capacity can hold.
  EXPECT_GT(r->rest.holding_margin, 0.0);
  EXPECT_LT(PendulumMoment(s.parameters) * std::sin(std::abs(r->rest.phi1)), 6 * 1.2 * 100.0);
}

// A run to rest is bounded before it runs like every semicycle stop: by
// max_time (work_bound.h), and a stick-slip run that never sticks stops there.
TEST(StickSlip, RunToRestIsBoundedByMaxTime) {
  Scenario s = PreloadScenario(FrictionLawKind::kStickSlip, 1.0, 1.0);
  s.stop.max_time = 0.5;
  const RunWork w = WorstCaseWork(s);
  EXPECT_EQ(w.attempts, static_cast<std::uint64_t>(std::ceil(0.5 / s.solver.step)) + 1);
  const Result<Summary> r = Simulate(s);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->status, RunStatus::kTimeLimit);
  EXPECT_FALSE(r->rest.at_rest);
  EXPECT_LE(static_cast<std::uint64_t>(r->stats.steps), w.attempts);
}

TEST(StickSlip, ThePapersLawCannotRunToRest) {
  Scenario s = PreloadScenario(FrictionLawKind::kKineticCoulomb, 100.0, 1.0);
  const Status st = ValidateScenario(s);
  ASSERT_FALSE(st.ok());
  EXPECT_EQ(st.field(), "stop.kind");
}

}  // namespace
}  // namespace swingplate
