// Cancellation within one step (README "The API": a cancelled call or an
// expired deadline stops its solver within one step): a stop requested at the
// N-th poll ends the run after exactly N - 1 step attempts, DP45's retries of
// a rejected step included, and a stop during the summary's post-processing
// ends the run cancelled instead of finishing the member analysis.
#include <gtest/gtest.h>

#include <cstdint>
#include <string>

#include "recording_sink.h"
#include "solver/simulation.h"
#include "test_scenarios.h"

namespace swingplate {
namespace {

using testing::PaperScenario;

std::uint64_t Attempts(const Summary& s) {
  return static_cast<std::uint64_t>(s.stats.steps + s.stats.rejected_steps);
}

// Answers "stop" from its `stop_at`-th poll on.
struct StopAtPoll : SampleSink {
  explicit StopAtPoll(long n) : stop_at(n) {}
  void OnSample(long, const SampleValues&) override {}
  bool ShouldStop() override { return ++polls >= stop_at; }
  long stop_at;
  long polls = 0;
};

TEST(CancelWithinOneStep, Dp45StopsBeforeTheNextAttemptEvenBetweenRetries) {
  const Scenario s = testing::RejectingDp45Scenario();
  const Result<Summary> full = Simulate(s);
  ASSERT_TRUE(full.ok());
  ASSERT_GT(full->stats.rejected_steps, 2);
  int between_retries = 0;
  for (long n = 1; n <= static_cast<long>(Attempts(*full)); ++n) {
    StopAtPoll sink(n);
    const Result<Summary> out = Simulate(s, &sink);
    ASSERT_TRUE(out.ok());
    ASSERT_EQ(out->status, RunStatus::kCancelled) << "stop at poll " << n;
    // Every attempt is preceded by a poll: the N-th poll comes after N - 1.
    ASSERT_EQ(Attempts(*out), static_cast<std::uint64_t>(n - 1)) << "stop at poll " << n;
    between_retries += out->message.find("between step attempts") != std::string::npos;
    // A cancelled run's summary has no member analysis.
    EXPECT_EQ(out->members[0].local_extrema, 0);
  }
  EXPECT_GT(between_retries, 0);  // some stops fell inside the rejection loop
}

TEST(CancelWithinOneStep, Rk4StopsBeforeTheNextStep) {
  Scenario s = PaperScenario(Preset::kPaperReproduction, 5e8, 0.0, 0.0);
  for (long n : {1L, 2L, 37L, 500L}) {
    StopAtPoll sink(n);
    const Result<Summary> out = Simulate(s, &sink);
    ASSERT_TRUE(out.ok());
    EXPECT_EQ(out->status, RunStatus::kCancelled);
    EXPECT_EQ(out->stats.steps, n - 1);
  }
}

// A stop requested after the last step (the semicycle end) is seen by the
// member analysis of the summary, which stops within StopPoll::kStride samples.
TEST(CancelWithinOneStep, StopDuringTheSummarysPostProcessing) {
  struct StopAfterTheLastStep : SampleSink {
    void OnSample(long, const SampleValues&) override {}
    void OnEvent(const Event& e) override { ended |= e.kind == Event::Kind::kSemicycleEnd; }
    bool ShouldStop() override {
      polls_after_end += ended;
      return ended;
    }
    bool ended = false;
    long polls_after_end = 0;
  } sink;
  Scenario s = PaperScenario(Preset::kPaperReproduction, 5e8, 0.0, 0.0);
  s.solver.step = 1e-5;  // ~100 k samples: many strides of the analysis
  const Result<Summary> out = Simulate(s, &sink);
  ASSERT_TRUE(out.ok());
  EXPECT_EQ(out->status, RunStatus::kCancelled);
  EXPECT_NE(out->message.find("post-processing"), std::string::npos) << out->message;
  EXPECT_EQ(sink.polls_after_end, 1);    // the first poll of the analysis stopped it
  EXPECT_TRUE(out->semicycle_complete);  // the run itself had ended

  // Without the stop the same run completes with its member analysis.
  const Result<Summary> full = Simulate(s);
  ASSERT_TRUE(full.ok());
  EXPECT_EQ(full->status, RunStatus::kOk);
  EXPECT_GT(full->members[0].local_extrema, 0);
}

}  // namespace
}  // namespace swingplate
