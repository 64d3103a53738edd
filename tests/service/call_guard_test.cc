// No exception escapes and no payload goes unanswered (issue 9.2), against
// real servers: request bytes that do not parse answer INVALID_ARGUMENT with a
// message and appear in the call log (gRPC alone answers UNIMPLEMENTED with
// an empty message); a worker that runs out of memory ends its call with
// RESOURCE_EXHAUSTED and the server keeps serving.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <iterator>
#include <string>

#include "service/call_log.h"
#include "service_test_support.h"

namespace swingplate::testing {
namespace {

// A length-delimited field 1 that claims 127 bytes and has none: no protobuf
// message parses from it.
const std::string kGarbage("\x0a\x7f", 2);

// Collects what the process writes to stderr (the call log) while alive.
class StderrCapture {
 public:
  explicit StderrCapture(const std::string& path) : path_(path) {
    std::fflush(stderr);
    saved_ = dup(STDERR_FILENO);
    const int fd = open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
    dup2(fd, STDERR_FILENO);
    close(fd);
  }
  ~StderrCapture() { Restore(); }
  std::string Text() {
    Restore();
    std::ifstream in(path_);
    return std::string(std::istreambuf_iterator<char>(in), {});
  }

 private:
  void Restore() {
    if (saved_ < 0) return;
    std::fflush(stderr);
    dup2(saved_, STDERR_FILENO);
    close(saved_);
    saved_ = -1;
  }
  std::string path_;
  int saved_ = -1;
};

TEST(CallGuardTest, UnparseablePayloadsAnswerInvalidArgumentAndAreLogged) {
  TempDir dir;
  StderrCapture capture(dir.File("stderr.log"));
  std::string log;
  {
    InProcessServer server;
    service::SetLogLevel(service::LogLevel::kWarning);  // the test support's default is kError
    // Unary and server-streaming methods of both services; a generic stub
    // sends the bytes as they are.
    for (const char* method :
         {"/swingplate.v1.SimulationService/Evaluate", "/swingplate.v1.SimulationService/Simulate",
          "/swingplate.v1.SimulationService/RunSweep",
          "/swingplate.v1.SimulationService/GetModelInfo", "/swingplate.v1.JobService/SubmitJob",
          "/swingplate.v1.JobService/GetJob", "/swingplate.v1.JobService/WatchJob",
          "/swingplate.v1.JobService/ListJobs", "/swingplate.v1.JobService/CancelJob",
          "/swingplate.v1.JobService/GetJobResults", "/grpc.health.v1.Health/Check"}) {
      std::string reply;
      const grpc::Status status = RawUnary(server.stubs().channel, method, kGarbage, &reply);
      EXPECT_EQ(status.error_code(), grpc::StatusCode::INVALID_ARGUMENT) << method;
      EXPECT_NE(status.error_message().find("does not parse as the request message of " +
                                            std::string(method)),
                std::string::npos)
          << method << ": " << status.error_message();
      ExpectBadRequest(status, "request");
    }
    // The server is unharmed; a parseable request still works.
    EXPECT_EQ(HealthStatus(server.stubs().channel), 1);
    v1::EvaluateRequest request;
    *request.add_scenarios() = ScenarioMessage(0.01);
    v1::EvaluateResponse response;
    grpc::ClientContext context;
    EXPECT_TRUE(server.sim().Evaluate(&context, request, &response).ok());
  }
  service::SetLogLevel(service::LogLevel::kError);
  log = capture.Text();
  for (const char* method : {"Evaluate", "Simulate", "SubmitJob", "WatchJob"}) {
    EXPECT_NE(log.find(std::string("msg=call method=") + method), std::string::npos) << log;
  }
  EXPECT_NE(log.find("status=INVALID_ARGUMENT"), std::string::npos) << log;
}

bool LimitAddressSpace(pid_t pid, rlim_t bytes) {
  const rlimit limit{bytes, RLIM_INFINITY};
  return prlimit(pid, RLIMIT_AS, &limit, nullptr) == 0;
}

TEST(CallGuardTest, AWorkerOutOfMemoryEndsItsCallAndTheServerStaysUp) {
  if (kSanitizedBuild)
    GTEST_SKIP() << "RLIMIT_AS cannot starve a sanitizer's process (terabytes of shadow memory)";
  TempDir dir;
  ChildServer child({"--db", dir.File("jobs.sqlite"), "--threads", "1"});
  ASSERT_GT(child.port(), 0);
  auto channel = Connect(child.port());
  Stubs stubs(channel);
  ASSERT_EQ(HealthStatus(channel), 1);
  // A run whose summary series (tens of bytes per step) outgrow 32 MiB of
  // address space left to the process: the solve on the worker gets
  // std::bad_alloc, which escaped the worker thread and aborted the server.
  v1::EvaluateRequest big;
  *big.add_scenarios() = ScenarioMessage(100);
  big.mutable_scenarios(0)->mutable_model()->set_friction_radius_m(0);  // never locks
  big.mutable_scenarios(0)->mutable_solver()->set_step_s(2e-5);         // 5e6 steps
  ASSERT_TRUE(LimitAddressSpace(child.pid(), child.VirtualBytes() + (32u << 20)));
  v1::EvaluateResponse response;
  grpc::ClientContext context;
  context.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(120));
  const grpc::Status status = stubs.sim->Evaluate(&context, big, &response);
  ASSERT_TRUE(LimitAddressSpace(child.pid(), RLIM_INFINITY));
  EXPECT_EQ(status.error_code(), grpc::StatusCode::RESOURCE_EXHAUSTED) << status.error_message();
  EXPECT_NE(status.error_message().find("out of memory"), std::string::npos)
      << status.error_message();
  // Still serving, and the memory came back: a normal call succeeds.
  EXPECT_EQ(HealthStatus(channel), 1);
  v1::EvaluateRequest small;
  *small.add_scenarios() = ScenarioMessage(0.01);
  grpc::ClientContext again;
  EXPECT_TRUE(stubs.sim->Evaluate(&again, small, &response).ok());
}

}  // namespace
}  // namespace swingplate::testing
