// Simulate streams for live views over a real loopback connection: a batch
// also leaves when its oldest sample has waited max_batch_latency_s, so a slow
// run shows its first samples at once; the samples themselves never depend on
// the flush interval.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstring>
#include <limits>

#include "service_test_support.h"
#include "solver/channels.h"

namespace swingplate::testing {
namespace {

using Clock = std::chrono::steady_clock;

class SimulateFlushTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { server_ = new InProcessServer(); }
  static void TearDownTestSuite() {
    delete server_;
    server_ = nullptr;
  }
  static InProcessServer* server_;
};
InProcessServer* SimulateFlushTest::server_ = nullptr;

// What the first batches of a stream looked like and when they came.
struct FirstBatches {
  grpc::Status status;
  std::vector<v1::SampleBatch> batches;
  double header_to_first_batch_s = 0;
  bool summary_seen = false;
};

// Reads the header and `wanted` batches, then cancels the call.
FirstBatches ReadFirstBatches(v1::SimulationService::Stub& stub, const v1::SimulateRequest& request,
                              size_t wanted) {
  grpc::ClientContext context;
  context.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(60));
  auto reader = stub.Simulate(&context, request);
  FirstBatches out;
  v1::SimulateResponse response;
  Clock::time_point header_at;
  while (out.batches.size() < wanted && reader->Read(&response)) {
    if (response.has_header()) header_at = Clock::now();
    if (response.has_summary()) out.summary_seen = true;
    if (!response.has_batch()) continue;
    if (out.batches.empty())
      out.header_to_first_batch_s = std::chrono::duration<double>(Clock::now() - header_at).count();
    out.batches.push_back(response.batch());
  }
  context.TryCancel();
  while (reader->Read(&response)) {
  }
  out.status = reader->Finish();
  return out;
}

// A frictionless 190 s run at h = 2e-5 (9.5 M steps), phi1 only, every
// 1000th step: a full batch (8192 samples with one channel) would take 8.2 M
// steps, seconds of solving; the flush interval sends the first samples after
// about 50 ms.
v1::SimulateRequest SlowSparseRun(double max_batch_latency_s) {
  v1::SimulateRequest request;
  *request.mutable_scenario() = EndlessScenario();
  request.mutable_history()->add_channels("phi1");
  request.mutable_history()->set_decimation(1000);
  request.set_max_batch_latency_s(max_batch_latency_s);
  return request;
}

TEST_F(SimulateFlushTest, SlowRunsFirstBatchLeavesWithinTheFlushInterval) {
  const FirstBatches first = ReadFirstBatches(server_->sim(), SlowSparseRun(0.05), 3);
  ASSERT_EQ(first.batches.size(), 3u) << first.status.error_message();
  EXPECT_FALSE(first.summary_seen);
  // Generous margin for a loaded machine: 0.05 s asked, 5 s allowed; a full
  // batch needs the whole run up to 164 s of simulated time.
  EXPECT_LT(first.header_to_first_batch_s, 5.0);
  uint64_t next = 0;
  for (size_t i = 0; i < first.batches.size(); ++i) {
    const v1::SampleBatch& b = first.batches[i];
    EXPECT_EQ(b.sequence(), i);
    EXPECT_EQ(b.first_sample(), next);
    EXPECT_GT(b.count(), 0u);
    EXPECT_LT(b.count(), 8192u) << "batch " << i << " waited until it was full";
    next += b.count();
  }
  EXPECT_EQ(first.status.error_code(), grpc::StatusCode::CANCELLED);
}

// The same stream with the interval at its maximum: the first batch is full.
TEST_F(SimulateFlushTest, LongFlushIntervalSendsFullBatches) {
  v1::SimulateRequest request = SlowSparseRun(3600);
  request.mutable_history()->set_decimation(20);  // 8192 samples = 164 k steps
  const FirstBatches first = ReadFirstBatches(server_->sim(), request, 1);
  ASSERT_EQ(first.batches.size(), 1u) << first.status.error_message();
  EXPECT_EQ(first.batches[0].count(), 8192u);
}

// Only batch boundaries depend on the clock: a stream flushed at every
// coarse clock tick carries the in-library run's samples bit for bit.
TEST_F(SimulateFlushTest, SamplesDoNotDependOnTheFlushInterval) {
  v1::SimulateRequest request;
  *request.mutable_scenario() = ScenarioMessage(0, "paper_reproduction");
  request.mutable_scenario()->mutable_solver()->set_step_s(1e-4);  // ~10 k steps
  request.set_max_batch_latency_s(1e-9);
  const StreamRecord stream = ReadSimulate(server_->sim(), request);
  ASSERT_TRUE(stream.status.ok()) << stream.status.error_message();
  const ReferenceRun reference = RunInLibrary(request.scenario());
  ASSERT_EQ(stream.SampleCount(), reference.samples.size());
  const auto columns = stream.Columns();
  for (int c = 0; c < kNumChannels; ++c) {
    for (size_t i = 0; i < reference.samples.size(); ++i) {
      const double expected = reference.samples[i][static_cast<size_t>(c)];
      ASSERT_EQ(std::memcmp(&columns[static_cast<size_t>(c)][i], &expected, sizeof expected), 0)
          << GetChannelInfo(c).name << " sample " << i;
    }
  }
  uint64_t next = 0;
  for (const v1::SampleBatch& b : stream.batches) {
    EXPECT_EQ(b.first_sample(), next);
    next += b.count();
  }
}

// max_samples on a 190 s RK4 run (9.5 M steps): the decimation comes from the
// step count known before the run, not from a counting run (which would take
// the whole run, 13 s here unloaded, before the header).
TEST_F(SimulateFlushTest, MaxSamplesDoesNotDelayTheFirstBatch) {
  v1::SimulateRequest request;
  *request.mutable_scenario() = EndlessScenario();
  request.mutable_history()->add_channels("phi1");
  request.mutable_history()->set_max_samples(1000);
  request.set_batch_size(10);
  const auto start = Clock::now();
  const FirstBatches first = ReadFirstBatches(server_->sim(), request, 1);
  const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
  ASSERT_EQ(first.batches.size(), 1u) << first.status.error_message();
  EXPECT_EQ(first.batches[0].first_sample(), 0u);
  EXPECT_LT(seconds, 5.0);
}

TEST_F(SimulateFlushTest, FlushIntervalOutsideItsRangeIsRefused) {
  for (const double bad : {-0.01, 3600.5, std::numeric_limits<double>::quiet_NaN(),
                           std::numeric_limits<double>::infinity()}) {
    v1::SimulateRequest request;
    *request.mutable_scenario() = ScenarioMessage(0.05);
    request.set_max_batch_latency_s(bad);
    const StreamRecord stream = ReadSimulate(server_->sim(), request);
    ExpectBadRequest(stream.status, "max_batch_latency_s");
  }
}

}  // namespace
}  // namespace swingplate::testing
