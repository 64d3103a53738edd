// Slow and stalled readers against a real server over loopback (issue 9.3):
// a Simulate stream restarts its run for a stalled reader at most
// max_stream_restarts times (no recompute-from-zero amplification), then waits
// for the reader on its worker and fails with RESOURCE_EXHAUSTED when the
// reader takes nothing for stream_stall_timeout; the server caps the streams
// open at once; a resumed stream repeats no event and loses none.
#include <gtest/gtest.h>

#include <chrono>
#include <cstring>
#include <thread>
#include <vector>

#include "service/stream_gauges.h"
#include "service_test_support.h"
#include "solver/channels.h"

namespace swingplate::testing {
namespace {

using std::chrono::milliseconds;

service::ServerOptions SlowReaderOptions(uint32_t restarts, milliseconds stall) {
  service::ServerOptions o = InProcessServer::Options();
  o.park_after = milliseconds(20);
  o.max_stream_restarts = restarts;
  o.stream_stall_timeout = stall;
  return o;
}

// 100 s at h = 1 ms without friction: 100,001 samples x 39 channels, 31 MB,
// far more than the transport's window and the outlet's queue.
v1::SimulateRequest LongFullResolutionRun() {
  v1::SimulateRequest request;
  *request.mutable_scenario() = ScenarioMessage(100);
  request.mutable_scenario()->mutable_model()->set_friction_radius_m(0);
  return request;
}

TEST(SlowReader, BurstyReaderRestartsTheRunAtMostMaxStreamRestartsTimes) {
  InProcessServer server(SlowReaderOptions(2, std::chrono::seconds(30)));
  const v1::SimulateRequest request = LongFullResolutionRun();
  const int64_t parks_before = service::StreamGauges::parks.load();
  grpc::ClientContext context;
  context.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(120));
  auto reader = server.sim().Simulate(&context, request);
  v1::SimulateResponse response;
  uint64_t next = 0, messages = 0;
  std::vector<double> phi1;
  while (reader->Read(&response)) {
    // Pauses of 0.15 s every 16 messages (~1.3 MB): each one parks the
    // producer (20 ms) unless its restarts are spent.
    if (++messages % 16 == 0) std::this_thread::sleep_for(milliseconds(150));
    if (!response.has_batch()) continue;
    ASSERT_EQ(response.batch().first_sample(), next);
    next += response.batch().count();
    const auto columns = DecodeBatch(response.batch(), kNumChannels);
    phi1.insert(phi1.end(), columns[kPhi1].begin(), columns[kPhi1].end());
  }
  ASSERT_TRUE(reader->Finish().ok());
  const int64_t parks = service::StreamGauges::parks.load() - parks_before;
  std::printf("parks: %lld over %llu messages\n", static_cast<long long>(parks),
              static_cast<unsigned long long>(messages));
  EXPECT_LE(parks, 2);
  const ReferenceRun reference = RunInLibrary(request.scenario());
  ASSERT_EQ(next, reference.samples.size());
  for (size_t i = 0; i < next; ++i)
    ASSERT_EQ(std::memcmp(&phi1[i], &reference.samples[i][kPhi1], sizeof(double)), 0) << i;
}

TEST(SlowReader, StalledReaderFailsAfterTheStallTimeoutOnceRestartsAreSpent) {
  InProcessServer server(SlowReaderOptions(0, milliseconds(500)));
  grpc::ClientContext context;
  context.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(60));
  auto reader = server.sim().Simulate(&context, LongFullResolutionRun());
  v1::SimulateResponse response;
  ASSERT_TRUE(reader->Read(&response));
  ASSERT_TRUE(response.has_header());
  // Not reading: the run waits on its worker for 0.5 s, then gives it back.
  std::this_thread::sleep_for(milliseconds(600));
  EXPECT_TRUE(server.WaitUntilIdle(std::chrono::seconds(20)));
  uint64_t samples = 0;
  while (reader->Read(&response)) samples += response.has_batch() ? response.batch().count() : 0;
  const grpc::Status status = reader->Finish();
  ExpectQuotaFailure(status, "stream_stall_timeout");
  EXPECT_NE(status.error_message().find("resume_from_sample = " + std::to_string(samples)),
            std::string::npos)
      << status.error_message();
  EXPECT_LT(samples, 100001u);
}

TEST(StreamCap, StreamsBeyondTheCapAreRefusedUntilOneEnds) {
  service::ServerOptions options = InProcessServer::Options();
  options.limits.max_concurrent_streams = 2;
  InProcessServer server(options);
  v1::ModelInfo info;
  {
    grpc::ClientContext context;
    ASSERT_TRUE(server.sim().GetModelInfo(&context, v1::GetModelInfoRequest(), &info).ok());
  }
  EXPECT_EQ(info.limits().max_concurrent_streams(), 2u);

  v1::SimulateRequest endless;
  *endless.mutable_scenario() = EndlessScenario();
  endless.mutable_history()->add_channels("phi1");
  std::vector<std::unique_ptr<grpc::ClientContext>> contexts;
  std::vector<std::unique_ptr<grpc::ClientReader<v1::SimulateResponse>>> open;
  for (int i = 0; i < 2; ++i) {
    contexts.push_back(std::make_unique<grpc::ClientContext>());
    open.push_back(server.sim().Simulate(contexts.back().get(), endless));
    v1::SimulateResponse header;
    ASSERT_TRUE(open.back()->Read(&header));
  }
  const StreamRecord refused = ReadSimulate(server.sim(), endless);
  ExpectQuotaFailure(refused.status, "max_concurrent_streams");
  {
    grpc::ClientContext context;
    v1::SweepRequest sweep;
    *sweep.mutable_sweep() = LinearSweep(ScenarioMessage(0.05), "stiffness", 1e8, 5e8, 2);
    auto sweep_reader = server.sim().RunSweep(&context, sweep);
    v1::SweepResponse r;
    while (sweep_reader->Read(&r)) {
    }
    ExpectQuotaFailure(sweep_reader->Finish(), "max_concurrent_streams");
  }

  // One ends: its slot is free again once the call is done.
  contexts[0]->TryCancel();
  v1::SimulateResponse r;
  while (open[0]->Read(&r)) {
  }
  EXPECT_EQ(open[0]->Finish().error_code(), grpc::StatusCode::CANCELLED);
  v1::SimulateRequest small;
  *small.mutable_scenario() = ScenarioMessage(0.05);
  grpc::Status admitted;
  for (int attempt = 0; attempt < 100; ++attempt) {
    admitted = ReadSimulate(server.sim(), small).status;
    if (admitted.ok()) break;
    std::this_thread::sleep_for(milliseconds(50));
  }
  EXPECT_TRUE(admitted.ok()) << admitted.error_message();
  contexts[1]->TryCancel();
  while (open[1]->Read(&r)) {
  }
  (void)open[1]->Finish();
}

// Events follow the batch that reaches their step (SampleBatch.events_following):
// a client cut off after any message keeps its complete batches with their
// events, resumes from the end of the last one, and ends with every event
// exactly once.
TEST(ResumedEvents, NoEventTwiceAndNoneLostWhereverTheStreamBreaks) {
  InProcessServer server;
  for (const uint32_t decimation : {1u, 3u}) {
    SCOPED_TRACE(decimation);
    v1::SimulateRequest request;
    *request.mutable_scenario() = ScenarioMessage(0, "paper_reproduction");
    request.mutable_history()->add_channels("phi1");
    request.mutable_history()->set_decimation(decimation);
    request.set_include_events(true);
    request.set_batch_size(64);
    const StreamRecord full = ReadSimulate(server.sim(), request);
    ASSERT_TRUE(full.status.ok()) << full.status.error_message();
    ASSERT_GE(full.events.size(), 3u);
    ASSERT_GE(full.batches.size(), 4u);

    // Replay the full stream's messages; after each cut, what a client keeps.
    size_t batch_index = 0, event_index = 0;
    uint64_t complete_end = 0;   // end of the last complete batch
    size_t complete_events = 0;  // events kept with the complete batches
    uint64_t open_end = 0;       // a batch received, its events not all yet
    uint32_t open_missing = 0;
    for (size_t cut = 1; cut < full.order.size(); ++cut) {
      const std::string& kind = full.order[cut - 1];
      if (kind == "batch") {
        const v1::SampleBatch& b = full.batches[batch_index++];
        open_end = b.first_sample() + b.count();
        open_missing = b.events_following();
      } else if (kind == "event") {
        ++event_index;
        if (open_missing > 0) --open_missing;
      }
      if (kind == "batch" || kind == "event") {
        if (open_end > complete_end && open_missing == 0) {
          complete_end = open_end;
          complete_events = event_index;
        }
      }
      if (kind == "header") continue;
      request.set_resume_from_sample(complete_end);
      const StreamRecord resumed = ReadSimulate(server.sim(), request);
      ASSERT_TRUE(resumed.status.ok());
      ASSERT_EQ(complete_events + resumed.events.size(), full.events.size()) << "cut " << cut;
      for (size_t i = 0; i < resumed.events.size(); ++i) {
        const v1::Event& want = full.events[complete_events + i];
        ASSERT_EQ(resumed.events[i].step(), want.step()) << "cut " << cut << " event " << i;
        ASSERT_EQ(resumed.events[i].kind(), want.kind());
        ASSERT_EQ(resumed.events[i].hinge(), want.hinge());
      }
    }
  }
}

}  // namespace
}  // namespace swingplate::testing
