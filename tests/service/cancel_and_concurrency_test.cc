// Cancellation, deadlines and flow control over a real loopback connection:
// cancelled work stops and frees its worker; a stalled reader parks its
// producer (bounded queue, no worker held) and still receives every sample;
// 32 concurrent streaming clients plus a sweep all get correct results.
#include <gtest/gtest.h>

#include <cstring>
#include <thread>

#include "convert/scenario_conversion.h"
#include "service/stream_gauges.h"
#include "service_test_support.h"
#include "solver/channels.h"

namespace swingplate::testing {
namespace {

using std::chrono::milliseconds;
using std::chrono::system_clock;

class CancelTest : public ::testing::Test {
 protected:
  void SetUp() override { server_ = std::make_unique<InProcessServer>(); }
  void TearDown() override { server_.reset(); }
  // The server answers a short call: a worker is free.
  void ExpectServerResponsive() {
    v1::EvaluateRequest request;
    *request.add_scenarios() = ScenarioMessage(0.01);
    v1::EvaluateResponse response;
    grpc::ClientContext context;
    context.set_deadline(system_clock::now() + std::chrono::seconds(20));
    ASSERT_TRUE(server_->sim().Evaluate(&context, request, &response).ok());
    EXPECT_EQ(response.results(0).summary().status(), v1::RUN_STATUS_OK);
  }
  std::unique_ptr<InProcessServer> server_;
};

TEST_F(CancelTest, DeadlineStopsASimulateStreamAndFreesTheWorker) {
  v1::SimulateRequest request;
  *request.mutable_scenario() = EndlessScenario();
  request.mutable_history()->add_channels("t");
  grpc::ClientContext context;
  context.set_deadline(system_clock::now() + milliseconds(300));
  const StreamRecord stream = ReadSimulate(server_->sim(), request, &context);
  EXPECT_EQ(stream.status.error_code(), grpc::StatusCode::DEADLINE_EXCEEDED);
  EXPECT_GT(stream.SampleCount(), 0u);
  EXPECT_TRUE(server_->WaitUntilIdle(std::chrono::seconds(5)));  // the solve would take minutes
  ExpectServerResponsive();
}

TEST_F(CancelTest, ClientCancelStopsTheStream) {
  v1::SimulateRequest request;
  *request.mutable_scenario() = EndlessScenario();
  grpc::ClientContext context;
  auto reader = server_->sim().Simulate(&context, request);
  v1::SimulateResponse response;
  int batches = 0;
  while (reader->Read(&response)) {
    if (response.has_batch() && ++batches == 3) context.TryCancel();
  }
  EXPECT_EQ(reader->Finish().error_code(), grpc::StatusCode::CANCELLED);
  EXPECT_TRUE(server_->WaitUntilIdle(std::chrono::seconds(5)));
  ExpectServerResponsive();
}

TEST_F(CancelTest, DeadlineStopsEvaluateAndSweep) {
  {
    v1::EvaluateRequest request;
    for (int i = 0; i < 4; ++i) *request.add_scenarios() = EndlessScenario();
    v1::EvaluateResponse response;
    grpc::ClientContext context;
    context.set_deadline(system_clock::now() + milliseconds(200));
    EXPECT_EQ(server_->sim().Evaluate(&context, request, &response).error_code(),
              grpc::StatusCode::DEADLINE_EXCEEDED);
  }
  EXPECT_TRUE(server_->WaitUntilIdle(std::chrono::seconds(5)));
  {
    v1::SweepRequest request;
    *request.mutable_sweep() = LinearSweep(EndlessScenario(), "stiffness", 1e8, 5e8, 50);
    grpc::ClientContext context;
    context.set_deadline(system_clock::now() + milliseconds(300));
    auto reader = server_->sim().RunSweep(&context, request);
    v1::SweepResponse response;
    while (reader->Read(&response)) {
    }
    EXPECT_EQ(reader->Finish().error_code(), grpc::StatusCode::DEADLINE_EXCEEDED);
  }
  EXPECT_TRUE(server_->WaitUntilIdle(std::chrono::seconds(5)));
  ExpectServerResponsive();
}

TEST_F(CancelTest, StalledReaderParksTheProducerAndStillGetsEverySample) {
  v1::SimulateRequest request;
  *request.mutable_scenario() = ScenarioMessage(100);  // 100,001 samples x 39 channels: 31 MB
  request.mutable_scenario()->mutable_model()->set_friction_radius_m(0);  // no locking
  const int64_t parks_before = service::StreamGauges::parks.load();
  grpc::ClientContext context;
  context.set_deadline(system_clock::now() + std::chrono::seconds(60));
  auto reader = server_->sim().Simulate(&context, request);
  v1::SimulateResponse response;
  ASSERT_TRUE(reader->Read(&response));
  ASSERT_TRUE(response.has_header());
  const size_t channels = static_cast<size_t>(response.header().channels_size());

  // Stop reading. The producer fills the transport's window and the bounded
  // queue, parks, and hands its worker back.
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while (service::StreamGauges::parks.load() == parks_before &&
         std::chrono::steady_clock::now() < until) {
    std::this_thread::sleep_for(milliseconds(10));
  }
  EXPECT_GT(service::StreamGauges::parks.load(), parks_before) << "the producer never parked";
  EXPECT_TRUE(server_->WaitUntilIdle(std::chrono::seconds(5)));
  const int64_t queued = service::StreamGauges::queued_messages.load();
  EXPECT_LE(queued,
            static_cast<int64_t>(server_->server().environment().stream_queue_messages) + 2);
  EXPECT_LT(service::StreamGauges::queued_bytes.load(), 8 << 20);

  // Resume reading: the rest arrives, recomputed and skipped, without a gap.
  std::vector<std::vector<double>> columns(channels);
  uint64_t next = 0, sequence = 0;
  while (reader->Read(&response)) {
    if (!response.has_batch()) continue;
    EXPECT_EQ(response.batch().first_sample(), next);
    EXPECT_EQ(response.batch().sequence(), sequence++);
    next += response.batch().count();
    auto part = DecodeBatch(response.batch(), channels);
    for (size_t c : {size_t{kTime}, size_t{kPhi1}, size_t{kN2}}) {
      columns[c].insert(columns[c].end(), part[c].begin(), part[c].end());
    }
  }
  ASSERT_TRUE(reader->Finish().ok());
  const ReferenceRun reference = RunInLibrary(request.scenario());
  ASSERT_EQ(next, reference.samples.size());
  for (size_t c : {size_t{kTime}, size_t{kPhi1}, size_t{kN2}}) {
    for (size_t i = 0; i < next; ++i) {
      ASSERT_EQ(std::memcmp(&columns[c][i], &reference.samples[i][c], sizeof(double)), 0)
          << c << " " << i;
    }
  }
}

TEST(ConcurrencyTest, ThirtyTwoStreamingClientsAndASweep) {
  InProcessServer server;
  constexpr int kClients = 32;
  const double stiffness[] = {1e8, 3e8, 5e8, 6.5e8};
  std::vector<v1::Scenario> scenarios;
  std::vector<ReferenceRun> references;
  for (double c : stiffness) {
    v1::Scenario s = ScenarioMessage(0, "paper_reproduction");
    s.mutable_model()->set_stiffness_n_per_m(c);
    scenarios.push_back(s);
    references.push_back(RunInLibrary(s));
  }

  v1::SweepRequest sweep;
  *sweep.mutable_sweep() = LinearSweep(ScenarioMessage(0.5), "damping", 0.01, 0.3, 20);
  std::vector<v1::SweepResponse> sweep_messages;
  grpc::Status sweep_status;
  std::thread sweeper([&] {
    Stubs stubs(Connect(server.port()));
    grpc::ClientContext context;
    auto reader = stubs.sim->RunSweep(&context, sweep);
    v1::SweepResponse r;
    while (reader->Read(&r)) sweep_messages.push_back(r);
    sweep_status = reader->Finish();
  });

  std::vector<std::string> failures(kClients);
  std::vector<std::thread> clients;
  for (int i = 0; i < kClients; ++i) {
    clients.emplace_back([&, i] {
      Stubs stubs(Connect(server.port()));
      v1::SimulateRequest request;
      *request.mutable_scenario() = scenarios[static_cast<size_t>(i % 4)];
      request.set_batch_size(128);
      const StreamRecord stream = ReadSimulate(*stubs.sim, request);
      const ReferenceRun& reference = references[static_cast<size_t>(i % 4)];
      if (!stream.status.ok()) {
        failures[static_cast<size_t>(i)] = stream.status.error_message();
        return;
      }
      const auto columns = stream.Columns();
      if (columns.empty() || columns[0].size() != reference.samples.size()) {
        failures[static_cast<size_t>(i)] = "wrong sample count";
        return;
      }
      for (size_t c = 0; c < columns.size(); ++c) {
        for (size_t k = 0; k < columns[c].size(); ++k) {
          if (std::memcmp(&columns[c][k], &reference.samples[k][c], sizeof(double)) != 0) {
            failures[static_cast<size_t>(i)] = "sample differs";
            return;
          }
        }
      }
    });
  }
  for (std::thread& t : clients) t.join();
  sweeper.join();
  for (int i = 0; i < kClients; ++i)
    EXPECT_EQ(failures[static_cast<size_t>(i)], "") << "client " << i;

  ASSERT_TRUE(sweep_status.ok()) << sweep_status.error_message();
  std::vector<int> seen(20, 0);
  for (const v1::SweepResponse& r : sweep_messages) {
    if (!r.has_point()) continue;
    const uint64_t index = r.point().index();
    ASSERT_LT(index, 20u);
    ++seen[index];
    ASSERT_EQ(r.point().parameters_size(), 1);
    EXPECT_EQ(r.point().parameters(0).field(), "model.damping_factor");
    const double damping = r.point().parameters(0).value();
    EXPECT_NEAR(damping, 0.01 + (0.3 - 0.01) * static_cast<double>(index) / 19, 1e-15);
    v1::Scenario expected = sweep.sweep().base();
    expected.mutable_model()->set_damping_factor(damping);
    EXPECT_TRUE(
        SameSummary(r.point().summary(), convert::ToMessage(RunInLibrary(expected).summary)))
        << "point " << index;
  }
  for (int n : seen) EXPECT_EQ(n, 1);
}

}  // namespace
}  // namespace swingplate::testing
