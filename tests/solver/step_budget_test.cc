// The step budget (SolverOptions::max_step_attempts) and the worst-case work of a run
// (solver/work_bound.h): a budget of N ends the run after exactly N attempts
// with RunStatus::kStepLimit, its samples are the unlimited run's prefix, and
// the computed worst case is never below what a run actually does.
#include <gtest/gtest.h>

#include <cstdint>
#include <limits>
#include <random>

#include "recording_sink.h"
#include "solver/simulation.h"
#include "solver/work_bound.h"
#include "test_scenarios.h"

namespace swingplate {
namespace {

using testing::PaperScenario;
using testing::RecordingSink;

constexpr std::uint64_t kMax = std::numeric_limits<std::uint64_t>::max();

// Attempts a run made: accepted steps plus rejected ones (DP45 counts every
// rejected or failed trial in rejected_steps; RK4 rejects nothing).
std::uint64_t Attempts(const Summary& s) {
  return static_cast<std::uint64_t>(s.stats.steps + s.stats.rejected_steps);
}

void ExpectPrefix(const RecordingSink& limited, const RecordingSink& full) {
  ASSERT_LE(limited.samples.size(), full.samples.size());
  for (size_t i = 0; i < limited.samples.size(); ++i)
    ASSERT_EQ(limited.samples[i], full.samples[i]) << "sample " << i;
}

TEST(StepBudget, Rk4EndsAfterExactlyTheBudgetWithTheUnlimitedRunsSamples) {
  const Scenario unlimited = PaperScenario(Preset::kPaperReproduction, 5e8, 1e-4, 0.0);
  RecordingSink full, limited;
  const Result<Summary> a = Simulate(unlimited, &full);
  Scenario s = unlimited;
  s.solver.max_step_attempts = 250;
  const Result<Summary> b = Simulate(s, &limited);
  ASSERT_TRUE(a.ok() && b.ok());
  ASSERT_EQ(a->status, RunStatus::kOk);
  EXPECT_EQ(b->status, RunStatus::kStepLimit);
  EXPECT_EQ(b->stats.steps, 250);
  EXPECT_EQ(limited.samples.size(), 251u);  // t = 0 and one per step
  ExpectPrefix(limited, full);
  EXPECT_DOUBLE_EQ(b->failure_time, 0.25);
  EXPECT_EQ(b->stats.final_time, b->failure_time);
  // The message names the budget and where the run got to.
  EXPECT_NE(b->message.find("solver.max_step_attempts = 250"), std::string::npos) << b->message;
  EXPECT_NE(b->message.find("t = 0.25"), std::string::npos) << b->message;
}

TEST(StepBudget, ABudgetThatSufficesChangesNothing) {
  const Scenario unlimited = PaperScenario(Preset::kPaperReproduction, 5e8, 1e-4, 0.0);
  const Result<Summary> a = Simulate(unlimited);
  ASSERT_TRUE(a.ok());
  Scenario exact = unlimited, one_short = unlimited;
  exact.solver.max_step_attempts = static_cast<std::uint64_t>(a->stats.steps);
  one_short.solver.max_step_attempts = exact.solver.max_step_attempts - 1;
  const Result<Summary> b = Simulate(exact), c = Simulate(one_short);
  ASSERT_TRUE(b.ok() && c.ok());
  EXPECT_EQ(b->status, RunStatus::kOk);
  EXPECT_EQ(b->tau, a->tau);
  EXPECT_EQ(b->members[0].end_value, a->members[0].end_value);
  EXPECT_EQ(c->status, RunStatus::kStepLimit);
}

TEST(StepBudget, Dp45CountsRejectedAttemptsAndKeepsTheAcceptedPrefix) {
  const Scenario unlimited = testing::RejectingDp45Scenario();
  RecordingSink full;
  const Result<Summary> a = Simulate(unlimited, &full);
  ASSERT_TRUE(a.ok());
  ASSERT_EQ(a->status, RunStatus::kOk) << a->message;
  ASSERT_GT(a->stats.rejected_steps, 2);
  for (std::uint64_t budget : {std::uint64_t{1}, Attempts(*a) / 3, Attempts(*a) - 1}) {
    SCOPED_TRACE(budget);
    Scenario s = unlimited;
    s.solver.max_step_attempts = budget;
    RecordingSink limited;
    const Result<Summary> b = Simulate(s, &limited);
    ASSERT_TRUE(b.ok());
    EXPECT_EQ(b->status, RunStatus::kStepLimit) << b->message;
    EXPECT_EQ(Attempts(*b), budget);
    EXPECT_EQ(limited.samples.size(), static_cast<size_t>(b->stats.steps) + 1);
    ExpectPrefix(limited, full);
    EXPECT_EQ(b->failure_time, limited.samples.back()[kTime]);
  }
  Scenario enough = unlimited;
  enough.solver.max_step_attempts = Attempts(*a);
  const Result<Summary> c = Simulate(enough);
  ASSERT_TRUE(c.ok());
  EXPECT_EQ(c->status, RunStatus::kOk);
  EXPECT_EQ(c->stats.final_time, a->stats.final_time);
}

TEST(StepBudget, ZeroIsRejected) {
  Scenario s = PaperScenario(Preset::kPaperReproduction, 5e8, 0.0, 0.0);
  s.solver.max_step_attempts = 0;
  const Result<Summary> out = Simulate(s);
  ASSERT_FALSE(out.ok());
  EXPECT_EQ(out.status().field(), "solver.max_step_attempts");
}

TEST(WorstCaseWork, Rk4BoundIsNeverBelowTheStepsTaken) {
  // Random end times and steps (short runs): the bound holds with the
  // shortened last step and with n h rounding either way around T.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> steps(1.0, 40.0),
      h(1e-5, 1e-3);  // RK4 is stable below ~3e-3 here
  for (int trial = 0; trial < 40; ++trial) {
    Scenario s = PaperScenario(Preset::kPaperReproduction, 5e8, 0.0, 0.0);
    s.solver.step = h(rng);
    s.stop.kind = StopCondition::Kind::kFinalTime;
    s.stop.final_time =
        trial % 4 == 0 ? s.solver.step * (trial / 4 + 1) : s.solver.step * steps(rng);
    const Result<Summary> out = Simulate(s);
    ASSERT_TRUE(out.ok());
    ASSERT_EQ(out->status, RunStatus::kOk);
    const RunWork w = WorstCaseWork(s);
    EXPECT_GE(w.attempts, static_cast<std::uint64_t>(out->stats.steps)) << s.stop.final_time;
    EXPECT_LE(w.attempts, static_cast<std::uint64_t>(out->stats.steps) + 1);
    EXPECT_GE(w.evaluations, static_cast<std::uint64_t>(out->stats.evaluations));
    EXPECT_GE(w.friction_iterations, static_cast<std::uint64_t>(out->stats.friction_iterations));
  }
}

TEST(FixedStepRunSamples, EqualsTheSamplesOfTheRun) {
  // Random end times and steps, exact multiples of h among them, long runs
  // (n h rounding drifts from T), and a budget that ends the run first.
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> steps(1.0, 400.0), h(1e-5, 1e-3);
  RecordingSink sink;
  for (int trial = 0; trial < 60; ++trial) {
    Scenario s = PaperScenario(Preset::kPaperReproduction, 5e8, 0.0, 0.0);
    for (HingeParameters& hinge : s.parameters.hinges) hinge.friction_radius = 0.0;  // no locking
    s.solver.step = trial % 5 == 0 ? 1e-3 : h(rng);
    s.stop.kind = StopCondition::Kind::kFinalTime;
    s.stop.final_time = trial % 3 == 0 ? s.solver.step * (trial + 1) : s.solver.step * steps(rng);
    if (trial % 5 == 0) s.stop.final_time = 0.001 * (trial + 7);  // 0.007, 0.012, ...: rounded
    if (trial % 7 == 0) s.solver.max_step_attempts = 5;
    sink.samples.clear();
    const Result<Summary> out = Simulate(s, &sink);
    ASSERT_TRUE(out.ok());
    EXPECT_EQ(FixedStepRunSamples(s), sink.samples.size())
        << "T = " << s.stop.final_time << ", h = " << s.solver.step;
  }
  Scenario dp45 = PaperScenario(Preset::kPaperReproduction, 5e8, 0.0, 0.0);
  dp45.solver.integrator = IntegratorKind::kDormandPrince45;
  EXPECT_EQ(FixedStepRunSamples(dp45), 0u);
}

TEST(WorstCaseWork, Dp45IsBoundedByItsBudgetOnly) {
  Scenario s = PaperScenario(Preset::kPaperReproduction, 5e8, 0.0, 0.0);
  s.solver.integrator = IntegratorKind::kDormandPrince45;
  s.solver.max_step_attempts = 1000;
  const RunWork w = WorstCaseWork(s);
  EXPECT_EQ(w.attempts, 1000u);
  EXPECT_EQ(w.samples, 1001u);
  EXPECT_EQ(w.evaluations, 6001u);  // FSAL: 6 new stages per attempt, plus t = 0
  EXPECT_EQ(w.friction_iterations, 6001u * 100u);
  s.solver.max_step = 1e-9;  // the step sizes do not bound DP45's work
  EXPECT_EQ(WorstCaseWork(s).attempts, 1000u);
}

TEST(WorstCaseWork, SaturatesInsteadOfOverflowing) {
  Scenario s = PaperScenario(Preset::kPaperReproduction, 5e8, 0.0, 0.0);
  s.solver.step = 1e-300;  // T / h = 2e301: no integer holds it
  s.solver.max_step_attempts = kMax;
  RunWork w = WorstCaseWork(s);
  EXPECT_EQ(w.attempts, kMax);
  EXPECT_EQ(w.samples, kMax);
  EXPECT_EQ(w.evaluations, kMax);
  EXPECT_EQ(w.friction_iterations, kMax);
  s.solver.max_step_attempts = 5;  // the budget still applies
  w = WorstCaseWork(s);
  EXPECT_EQ(w.attempts, 5u);
  EXPECT_EQ(w.evaluations, 21u);
  s.solver.max_step_attempts = 100'000'000;
  s.solver.step = 1e-3;
  s.stop.max_time = 20.0;  // the first-semicycle stop's safety limit
  EXPECT_EQ(WorstCaseWork(s).attempts, 20'001u);

  EXPECT_EQ(SaturatingCeil(0.0), 0u);
  EXPECT_EQ(SaturatingCeil(-3.5), 0u);
  EXPECT_EQ(SaturatingCeil(2.25), 3u);
  EXPECT_EQ(SaturatingCeil(18446744073709549568.0), 18446744073709549568u);  // 2^64 - 2^11
  EXPECT_EQ(SaturatingCeil(18446744073709551616.0), kMax);                   // 2^64
  EXPECT_EQ(SaturatingCeil(std::numeric_limits<double>::infinity()), kMax);
  EXPECT_EQ(SaturatingCeil(std::numeric_limits<double>::quiet_NaN()), kMax);
  EXPECT_EQ(SaturatingAdd(kMax - 1, 1), kMax);
  EXPECT_EQ(SaturatingAdd(kMax, 1), kMax);
  EXPECT_EQ(SaturatingMultiply(kMax / 2, 3), kMax);
  EXPECT_EQ(SaturatingMultiply(0, kMax), 0u);
}

}  // namespace
}  // namespace swingplate
