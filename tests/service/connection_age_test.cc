// --max-connection-age: the server asks old connections to go away (so a
// long-lived client reconnects and a load balancer can move it to a new
// replica), without cutting a stream that is still running.
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "service_test_support.h"

namespace swingplate::testing {
namespace {

using namespace std::chrono_literals;

service::ServerOptions WithMaxAge(std::chrono::milliseconds age) {
  service::ServerOptions o = InProcessServer::Options();
  o.max_connection_age = age;
  return o;
}

grpc_connectivity_state StateAfterOneCallAndAWait(InProcessServer& server) {
  grpc::ClientContext context;
  v1::GetModelInfoRequest request;
  v1::ModelInfo info;
  EXPECT_TRUE(server.sim().GetModelInfo(&context, request, &info).ok());
  EXPECT_EQ(server.stubs().channel->GetState(false), GRPC_CHANNEL_READY);
  std::this_thread::sleep_for(1500ms);
  return server.stubs().channel->GetState(false);
}

TEST(ConnectionAge, OldConnectionsAreAskedToReconnect) {
  InProcessServer aged(WithMaxAge(300ms));
  EXPECT_NE(StateAfterOneCallAndAWait(aged), GRPC_CHANNEL_READY);
  // The client reconnects transparently on the next call.
  grpc::ClientContext context;
  v1::ModelInfo info;
  EXPECT_TRUE(aged.sim().GetModelInfo(&context, v1::GetModelInfoRequest(), &info).ok());

  InProcessServer unlimited;  // the default: connections live as long as the client wants
  EXPECT_EQ(StateAfterOneCallAndAWait(unlimited), GRPC_CHANNEL_READY);
}

TEST(ConnectionAge, AStreamInProgressIsNotCut) {
  InProcessServer aged(WithMaxAge(200ms));
  // 60 s without friction at full resolution: ~19 MB, more than the socket
  // buffers hold, so the server is still sending long after the age limit.
  v1::SimulateRequest request;
  *request.mutable_scenario() = ScenarioMessage(60.0);
  request.mutable_scenario()->mutable_model()->set_friction_radius_m(0);
  grpc::ClientContext context;
  auto reader = aged.sim().Simulate(&context, request);
  v1::SimulateResponse response;
  uint64_t samples = 0;
  const auto start = std::chrono::steady_clock::now();
  while (reader->Read(&response)) {
    if (response.has_batch()) samples += response.batch().count();
    std::this_thread::sleep_for(5ms);  // a slow dashboard: the stream outlives the age limit
  }
  const grpc::Status status = reader->Finish();
  EXPECT_TRUE(status.ok()) << status.error_message();
  EXPECT_GT(std::chrono::steady_clock::now() - start, 600ms);
  EXPECT_EQ(samples, 60001u);
}

}  // namespace
}  // namespace swingplate::testing
