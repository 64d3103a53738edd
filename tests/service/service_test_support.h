// Test support for the service suites: an in-process server on a free
// loopback port with a private job database, the real swingplate-server binary
// as a child process, stream readers that decode the columnar batches, the
// in-library reference run, raw (stub-less) calls for health and reflection,
// and checks of the error details.
//
// Thread safety: the helpers are used from test threads; InProcessServer's
// stubs are thread-safe (gRPC stubs).
#pragma once

#include <grpcpp/grpcpp.h>
#include <gtest/gtest.h>

#include <chrono>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "service/server.h"
#include "solver/simulation.h"
#include "swingplate/v1/service.grpc.pb.h"

namespace swingplate::testing {

// A fresh directory under /tmp, removed with its files at destruction.
class TempDir {
 public:
  TempDir();
  ~TempDir();
  const std::string& path() const { return path_; }
  std::string File(const std::string& name) const { return path_ + "/" + name; }

 private:
  std::string path_;
};

struct Stubs {
  explicit Stubs(const std::shared_ptr<grpc::Channel>& channel);
  std::shared_ptr<grpc::Channel> channel;
  std::unique_ptr<v1::SimulationService::Stub> sim;
  std::unique_ptr<v1::JobService::Stub> jobs;
};

std::shared_ptr<grpc::Channel> Connect(int port);

class InProcessServer {
 public:
  explicit InProcessServer(service::ServerOptions options = Options());
  ~InProcessServer();
  // Defaults for tests: port 0, 2 workers, database in the server's TempDir.
  static service::ServerOptions Options();

  int port() const { return server_->port(); }
  service::SwingplateServer& server() { return *server_; }
  Stubs& stubs() { return *stubs_; }
  v1::SimulationService::Stub& sim() { return *stubs_->sim; }
  v1::JobService::Stub& jobs() { return *stubs_->jobs; }
  // Waits (up to `timeout`) until no task is queued or running on the pool.
  bool WaitUntilIdle(std::chrono::milliseconds timeout = std::chrono::seconds(10));

 private:
  TempDir dir_;
  std::unique_ptr<service::SwingplateServer> server_;
  std::unique_ptr<Stubs> stubs_;
};

// The real binary (SWINGPLATE_SERVER_BINARY) as a child process.
// True in ASan and TSan builds (scripts/sanitize.sh): their shadow memory,
// redzones and quarantine make RSS bounds meaningless and runs several times
// slower, so tests of memory bounds and of Release-speed time budgets skip.
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
inline constexpr bool kSanitizedBuild = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer)
inline constexpr bool kSanitizedBuild = true;
#else
inline constexpr bool kSanitizedBuild = false;
#endif
#else
inline constexpr bool kSanitizedBuild = false;
#endif

class ChildServer {
 public:
  explicit ChildServer(std::vector<std::string> args);
  ~ChildServer();  // SIGKILL if still running
  int port() const { return port_; }
  pid_t pid() const { return pid_; }
  void Signal(int sig);
  // Waits for the exit; returns the exit code (128 + signal when killed).
  int Wait();
  // Resident set size [bytes] from /proc.
  uint64_t ResidentBytes() const;
  // Peak resident set size [bytes] from /proc (VmHWM).
  uint64_t PeakResidentBytes() const;
  // Address space [bytes] from /proc (what RLIMIT_AS limits).
  uint64_t VirtualBytes() const;

 private:
  uint64_t StatusBytes(const std::string& field) const;  // a "kB" line of /proc/<pid>/status
  pid_t pid_ = -1;
  int port_ = 0;
};

// The real binary run to its exit, for servers that must refuse to start:
// its exit code (128 + signal if killed; -1 if it outlived `timeout` and was
// killed) and everything it wrote to stderr.
struct ServerExit {
  int code = -1;
  std::string stderr_text;
};
ServerExit RunServerToExit(std::vector<std::string> args,
                           std::chrono::milliseconds timeout = std::chrono::seconds(20));

// A scenario message: the given preset, stopping at `final_time_s` (0 keeps the
// first-semicycle stop).
v1::Scenario ScenarioMessage(double final_time_s = 0.05, const std::string& preset = "");

// A sweep of `base` with one linearly spaced axis.
v1::SweepSpec LinearSweep(const v1::Scenario& base, const std::string& field, double start,
                          double stop, uint32_t count);

// A frictionless (never locking) run of about 10 million steps: far longer
// than any test waits, within the default limits.
v1::Scenario EndlessScenario();

// Everything one Simulate stream delivered, in order.
struct StreamRecord {
  grpc::Status status;
  std::optional<v1::StreamHeader> header;
  std::vector<v1::SampleBatch> batches;
  std::vector<v1::Event> events;
  std::optional<v1::Summary> summary;
  std::vector<std::string> order;  // payload kinds: "header", "batch", "event", "summary"

  // Decoded samples: column c of the header's channels, concatenated batches.
  std::vector<std::vector<double>> Columns() const;
  uint64_t SampleCount() const;
};

StreamRecord ReadSimulate(v1::SimulationService::Stub& stub, const v1::SimulateRequest& request,
                          grpc::ClientContext* context = nullptr);

// column-major decoding of one batch with `channels` columns
std::vector<std::vector<double>> DecodeBatch(const v1::SampleBatch& batch, size_t channels);

// The in-library run of a scenario message (resolved by the converter).
struct ReferenceRun {
  std::vector<SampleValues> samples;
  std::vector<Event> events;
  Summary summary;
};
ReferenceRun RunInLibrary(const v1::Scenario& scenario);

// Summary messages equal except for wall time.
::testing::AssertionResult SameSummary(const v1::Summary& a, const v1::Summary& b);

// Checks of the google.rpc details in a status.
void ExpectBadRequest(const grpc::Status& status, const std::string& field);
// Polls GetJob (every 20 ms, at most `timeout`) until `job` is terminal; the
// job as last read. A failed GetJob is a test failure.
v1::Job PollUntilJobEnds(v1::JobService::Stub& jobs, v1::Job job, std::chrono::seconds timeout);
// The field of every FieldViolation of an INVALID_ARGUMENT status, in order.
std::vector<std::string> ViolationFields(const grpc::Status& status);
void ExpectQuotaFailure(const grpc::Status& status, const std::string& subject);

// Raw calls without generated stubs: request and response are serialized bytes.
grpc::Status RawUnary(const std::shared_ptr<grpc::Channel>& channel, const std::string& method,
                      const std::string& request, std::string* response);
// One request on a bidi stream, returns the first response.
grpc::Status RawBidiOnce(const std::shared_ptr<grpc::Channel>& channel, const std::string& method,
                         const std::string& request, std::string* response);

// grpc.health.v1.Health/Check for the whole server: 1 SERVING, 2 NOT_SERVING.
int HealthStatus(const std::shared_ptr<grpc::Channel>& channel, grpc::Status* status = nullptr);
// The same for one service name ("swingplate.v1.JobService").
int HealthStatusOf(const std::shared_ptr<grpc::Channel>& channel, const std::string& service);
// Service names listed by grpc.reflection.v1alpha.ServerReflection.
std::vector<std::string> ReflectedServices(const std::shared_ptr<grpc::Channel>& channel);

}  // namespace swingplate::testing
