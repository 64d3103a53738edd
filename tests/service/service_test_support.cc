#include "service_test_support.h"

#include <fcntl.h>
#include <google/protobuf/unknown_field_set.h>
#include <google/protobuf/util/message_differencer.h>
#include <grpcpp/generic/generic_stub.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <thread>

#include "convert/scenario_conversion.h"
#include "google/rpc/error_details.pb.h"
#include "google/rpc/status.pb.h"
#include "service/call_log.h"
#include "service/job_store.h"

namespace swingplate::testing {

TempDir::TempDir() {
  char pattern[] = "/tmp/swingplate-service-test-XXXXXX";
  const char* made = mkdtemp(pattern);
  path_ = made != nullptr ? made : "/tmp";
}

TempDir::~TempDir() {
  std::error_code ec;
  if (path_ != "/tmp") std::filesystem::remove_all(path_, ec);
}

Stubs::Stubs(const std::shared_ptr<grpc::Channel>& ch)
    : channel(ch), sim(v1::SimulationService::NewStub(ch)), jobs(v1::JobService::NewStub(ch)) {}

std::shared_ptr<grpc::Channel> Connect(int port) {
  grpc::ChannelArguments args;
  args.SetMaxReceiveMessageSize(16 << 20);
  return grpc::CreateCustomChannel("127.0.0.1:" + std::to_string(port),
                                   grpc::InsecureChannelCredentials(), args);
}

service::ServerOptions InProcessServer::Options() {
  service::ServerOptions o;
  o.listen = "127.0.0.1:0";
  o.threads = 2;
  o.db_path.clear();  // filled in by the constructor
  return o;
}

InProcessServer::InProcessServer(service::ServerOptions options) {
  if (options.db_path.empty()) options.db_path = dir_.File("jobs.sqlite");
  service::SetLogLevel(service::LogLevel::kError);
  auto started = service::SwingplateServer::Start(options);
  if (!started.ok()) {
    ADD_FAILURE() << "server did not start: " << started.status().message();
    std::abort();
  }
  server_ = std::move(started).value();
  stubs_ = std::make_unique<Stubs>(Connect(server_->port()));
}

InProcessServer::~InProcessServer() {
  stubs_.reset();
  server_->Shutdown(std::chrono::milliseconds(0));
}

bool InProcessServer::WaitUntilIdle(std::chrono::milliseconds timeout) {
  const auto until = std::chrono::steady_clock::now() + timeout;
  while (server_->pool().pending() > 0) {
    if (std::chrono::steady_clock::now() > until) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return true;
}

namespace {

// Spawns the server binary on a free loopback port with `args`; destroys
// `actions`. The child's pid, or -1 (a test failure is recorded).
pid_t SpawnServer(std::vector<std::string> args, posix_spawn_file_actions_t* actions) {
  std::vector<std::string> all = {SWINGPLATE_SERVER_BINARY, "--listen", "127.0.0.1:0"};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : all) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = -1;
  const int spawned = posix_spawn(&pid, argv[0], actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(actions);
  if (spawned != 0) {
    ADD_FAILURE() << "posix_spawn " << argv[0] << ": " << std::strerror(spawned);
    return -1;
  }
  return pid;
}

}  // namespace

ChildServer::ChildServer(std::vector<std::string> args) {
  // posix_spawn, not fork: this test process runs gRPC threads, and a fork
  // copies their locks mid-use (and would run any fork handlers); spawning
  // runs nothing of this process in the child.
  int out[2];
  if (pipe(out) != 0) return;
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, out[1], STDOUT_FILENO);
  if (std::getenv("SWINGPLATE_TEST_SERVER_LOGS") == nullptr) {
    posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, "/dev/null", O_WRONLY, 0);
  }
  posix_spawn_file_actions_addclose(&actions, out[0]);
  posix_spawn_file_actions_addclose(&actions, out[1]);
  const pid_t pid = SpawnServer(std::move(args), &actions);
  if (pid < 0) {
    close(out[0]);
    close(out[1]);
    return;
  }
  pid_ = pid;
  close(out[1]);
  // Read "LISTENING <port>\n" (10 s at most).
  std::string line;
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while (line.find('\n') == std::string::npos && std::chrono::steady_clock::now() < until) {
    pollfd p{out[0], POLLIN, 0};
    if (poll(&p, 1, 100) <= 0) continue;
    char buf[64];
    const ssize_t n = read(out[0], buf, sizeof buf);
    if (n <= 0) break;
    line.append(buf, static_cast<size_t>(n));
  }
  close(out[0]);
  if (line.rfind("LISTENING ", 0) == 0) port_ = std::atoi(line.c_str() + 10);
  EXPECT_GT(port_, 0) << "child server printed: " << line;
}

ChildServer::~ChildServer() {
  if (pid_ > 0) {
    kill(pid_, SIGKILL);
    Wait();
  }
}

void ChildServer::Signal(int sig) {
  if (pid_ > 0) kill(pid_, sig);
}

int ChildServer::Wait() {
  if (pid_ <= 0) return -1;
  int status = 0;
  waitpid(pid_, &status, 0);
  pid_ = -1;
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  if (WIFSIGNALED(status)) return 128 + WTERMSIG(status);
  return -1;
}

uint64_t ChildServer::ResidentBytes() const { return StatusBytes("VmRSS:"); }
uint64_t ChildServer::PeakResidentBytes() const { return StatusBytes("VmHWM:"); }

uint64_t ChildServer::VirtualBytes() const { return StatusBytes("VmSize:"); }

uint64_t ChildServer::StatusBytes(const std::string& field) const {
  std::ifstream in("/proc/" + std::to_string(pid_) + "/status");
  std::string key;
  while (in >> key) {
    if (key == field) {
      uint64_t kb = 0;
      in >> kb;
      return kb * 1024;
    }
    std::string rest;
    std::getline(in, rest);
  }
  return 0;
}

ServerExit RunServerToExit(std::vector<std::string> args, std::chrono::milliseconds timeout) {
  ServerExit out;
  TempDir dir;
  const std::string err_path = dir.File("stderr.txt");
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, err_path.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0600);
  const pid_t pid = SpawnServer(std::move(args), &actions);
  if (pid < 0) return out;
  const auto until = std::chrono::steady_clock::now() + timeout;
  int status = 0;
  pid_t done = 0;
  while ((done = waitpid(pid, &status, WNOHANG)) == 0 && std::chrono::steady_clock::now() < until) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  if (done == 0) {
    kill(pid, SIGKILL);
    waitpid(pid, &status, 0);
  } else if (WIFEXITED(status)) {
    out.code = WEXITSTATUS(status);
  } else if (WIFSIGNALED(status)) {
    out.code = 128 + WTERMSIG(status);
  }
  std::ifstream in(err_path);
  out.stderr_text.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  return out;
}

v1::Scenario ScenarioMessage(double final_time_s, const std::string& preset) {
  v1::Scenario s;
  s.set_preset(preset);
  if (final_time_s > 0) {
    s.mutable_stop()->set_kind(v1::STOP_FINAL_TIME);
    s.mutable_stop()->set_final_time_s(final_time_s);
  }
  return s;
}

v1::SweepSpec LinearSweep(const v1::Scenario& base, const std::string& field, double start,
                          double stop, uint32_t count) {
  v1::SweepSpec sweep;
  *sweep.mutable_base() = base;
  v1::Axis* axis = sweep.add_axes();
  axis->set_field(field);
  axis->mutable_linear()->set_start(start);
  axis->mutable_linear()->set_stop(stop);
  axis->mutable_linear()->set_count(count);
  return sweep;
}

v1::Scenario EndlessScenario() {
  v1::Scenario s = ScenarioMessage(190);
  s.mutable_model()->set_friction_radius_m(0);
  s.mutable_solver()->set_step_s(2e-5);
  return s;
}

std::vector<std::vector<double>> DecodeBatch(const v1::SampleBatch& batch, size_t channels) {
  std::vector<std::vector<double>> columns(channels, std::vector<double>(batch.count()));
  EXPECT_EQ(batch.data().size(), size_t{batch.count()} * channels * sizeof(double));
  if (batch.data().size() != size_t{batch.count()} * channels * sizeof(double)) return columns;
  for (size_t c = 0; c < channels; ++c) {
    std::memcpy(columns[c].data(), batch.data().data() + c * batch.count() * sizeof(double),
                batch.count() * sizeof(double));
  }
  return columns;
}

std::vector<std::vector<double>> StreamRecord::Columns() const {
  const size_t channels = header ? static_cast<size_t>(header->channels_size()) : 0;
  std::vector<std::vector<double>> columns(channels);
  for (const v1::SampleBatch& b : batches) {
    std::vector<std::vector<double>> part = DecodeBatch(b, channels);
    for (size_t c = 0; c < channels; ++c)
      columns[c].insert(columns[c].end(), part[c].begin(), part[c].end());
  }
  return columns;
}

uint64_t StreamRecord::SampleCount() const {
  uint64_t n = 0;
  for (const v1::SampleBatch& b : batches) n += b.count();
  return n;
}

StreamRecord ReadSimulate(v1::SimulationService::Stub& stub, const v1::SimulateRequest& request,
                          grpc::ClientContext* context) {
  grpc::ClientContext local;
  if (context == nullptr) {
    local.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(60));
    context = &local;
  }
  StreamRecord record;
  auto reader = stub.Simulate(context, request);
  v1::SimulateResponse response;
  while (reader->Read(&response)) {
    switch (response.payload_case()) {
      case v1::SimulateResponse::kHeader:
        record.header = response.header();
        record.order.push_back("header");
        break;
      case v1::SimulateResponse::kBatch:
        record.batches.push_back(response.batch());
        record.order.push_back("batch");
        break;
      case v1::SimulateResponse::kEvent:
        record.events.push_back(response.event());
        record.order.push_back("event");
        break;
      case v1::SimulateResponse::kSummary:
        record.summary = response.summary();
        record.order.push_back("summary");
        break;
      case v1::SimulateResponse::PAYLOAD_NOT_SET:
        record.order.push_back("empty");
        break;
    }
  }
  record.status = reader->Finish();
  return record;
}

namespace {

class Recorder final : public SampleSink {
 public:
  explicit Recorder(ReferenceRun* run) : run_(run) {}
  void OnSample(long /*index*/, const SampleValues& s) override { run_->samples.push_back(s); }
  void OnEvent(const Event& e) override { run_->events.push_back(e); }

 private:
  ReferenceRun* run_;
};

}  // namespace

ReferenceRun RunInLibrary(const v1::Scenario& message) {
  ReferenceRun run;
  Result<Scenario> scenario = convert::ResolveScenario(message);
  EXPECT_TRUE(scenario.ok()) << scenario.status().message();
  if (!scenario.ok()) return run;
  Recorder recorder(&run);
  Result<Summary> summary = Simulate(*scenario, &recorder);
  EXPECT_TRUE(summary.ok()) << summary.status().message();
  if (summary.ok()) run.summary = *summary;
  return run;
}

::testing::AssertionResult SameSummary(const v1::Summary& a, const v1::Summary& b) {
  google::protobuf::util::MessageDifferencer differ;
  differ.IgnoreField(v1::SolverStatistics::descriptor()->FindFieldByName("wall_seconds"));
  std::string report;
  differ.ReportDifferencesToString(&report);
  if (differ.Compare(a, b)) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << report;
}

namespace {

google::rpc::Status Details(const grpc::Status& status) {
  google::rpc::Status details;
  EXPECT_TRUE(details.ParseFromString(status.error_details())) << "no google.rpc.Status details";
  EXPECT_EQ(details.code(), static_cast<int>(status.error_code()));
  EXPECT_EQ(details.message(), status.error_message());
  return details;
}

}  // namespace

void ExpectBadRequest(const grpc::Status& status, const std::string& field) {
  ASSERT_EQ(status.error_code(), grpc::StatusCode::INVALID_ARGUMENT) << status.error_message();
  EXPECT_EQ(status.error_message().rfind(field + ":", 0), 0u)
      << "message \"" << status.error_message() << "\" does not start with \"" << field << ":\"";
  google::rpc::Status details = Details(status);
  ASSERT_EQ(details.details_size(), 1);
  google::rpc::BadRequest bad;
  ASSERT_TRUE(details.details(0).UnpackTo(&bad));
  ASSERT_GE(bad.field_violations_size(), 1);
  EXPECT_EQ(bad.field_violations(0).field(), field);
  EXPECT_FALSE(bad.field_violations(0).description().empty());
}

v1::Job PollUntilJobEnds(v1::JobService::Stub& jobs, v1::Job job, std::chrono::seconds timeout) {
  const auto until = std::chrono::steady_clock::now() + timeout;
  while (!service::IsTerminal(job.state()) && std::chrono::steady_clock::now() < until) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    v1::GetJobRequest get;
    get.set_job_id(job.job_id());
    grpc::ClientContext c;
    EXPECT_TRUE(jobs.GetJob(&c, get, &job).ok());
  }
  return job;
}

std::vector<std::string> ViolationFields(const grpc::Status& status) {
  std::vector<std::string> fields;
  google::rpc::BadRequest bad;
  const google::rpc::Status details = Details(status);
  if (details.details_size() != 1 || !details.details(0).UnpackTo(&bad)) return fields;
  for (const auto& v : bad.field_violations()) fields.push_back(v.field());
  return fields;
}

void ExpectQuotaFailure(const grpc::Status& status, const std::string& subject) {
  ASSERT_EQ(status.error_code(), grpc::StatusCode::RESOURCE_EXHAUSTED) << status.error_message();
  EXPECT_NE(status.error_message().find(subject), std::string::npos) << status.error_message();
  google::rpc::Status details = Details(status);
  ASSERT_EQ(details.details_size(), 1);
  google::rpc::QuotaFailure quota;
  ASSERT_TRUE(details.details(0).UnpackTo(&quota));
  ASSERT_EQ(quota.violations_size(), 1);
  EXPECT_EQ(quota.violations(0).subject(), subject);
}

namespace {

std::string ToBytes(const grpc::ByteBuffer& buffer) {
  std::vector<grpc::Slice> slices;
  std::string out;
  if (!buffer.Dump(&slices).ok()) return out;
  for (const grpc::Slice& s : slices)
    out.append(reinterpret_cast<const char*>(s.begin()), s.size());
  return out;
}

grpc::ByteBuffer FromBytes(const std::string& bytes) {
  grpc::Slice slice(bytes);
  return grpc::ByteBuffer(&slice, 1);
}

bool Await(grpc::CompletionQueue* cq, void* expected) {
  void* tag = nullptr;
  bool ok = false;
  if (!cq->Next(&tag, &ok)) return false;
  EXPECT_EQ(tag, expected);
  return ok;
}

}  // namespace

grpc::Status RawUnary(const std::shared_ptr<grpc::Channel>& channel, const std::string& method,
                      const std::string& request, std::string* response) {
  grpc::GenericStub stub(channel);
  grpc::ClientContext context;
  context.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(10));
  grpc::CompletionQueue cq;
  auto call = stub.PrepareUnaryCall(&context, method, FromBytes(request), &cq);
  call->StartCall();
  grpc::ByteBuffer reply;
  grpc::Status status;
  call->Finish(&reply, &status, reinterpret_cast<void*>(1));
  Await(&cq, reinterpret_cast<void*>(1));
  *response = ToBytes(reply);
  cq.Shutdown();
  return status;
}

grpc::Status RawBidiOnce(const std::shared_ptr<grpc::Channel>& channel, const std::string& method,
                         const std::string& request, std::string* response) {
  grpc::GenericStub stub(channel);
  grpc::ClientContext context;
  context.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(10));
  grpc::CompletionQueue cq;
  auto call = stub.PrepareCall(&context, method, &cq);
  void* const tag = reinterpret_cast<void*>(1);
  call->StartCall(tag);
  Await(&cq, tag);
  call->Write(FromBytes(request), tag);
  Await(&cq, tag);
  grpc::ByteBuffer reply;
  call->Read(&reply, tag);
  if (Await(&cq, tag)) *response = ToBytes(reply);
  call->WritesDone(tag);
  Await(&cq, tag);
  grpc::Status status;
  call->Finish(&status, tag);
  Await(&cq, tag);
  cq.Shutdown();
  return status;
}

namespace {

// Health/Check with a serialized HealthCheckRequest: the serving status.
int HealthCheck(const std::shared_ptr<grpc::Channel>& channel, const std::string& request,
                grpc::Status* status) {
  std::string reply;
  grpc::Status s = RawUnary(channel, "/grpc.health.v1.Health/Check", request, &reply);
  if (status != nullptr) *status = s;
  if (!s.ok()) return -1;
  google::protobuf::UnknownFieldSet fields;
  if (!fields.ParseFromString(reply)) return -1;
  for (int i = 0; i < fields.field_count(); ++i) {
    if (fields.field(i).number() == 1) return static_cast<int>(fields.field(i).varint());
  }
  return 0;  // UNKNOWN (the default value is not sent)
}

}  // namespace

int HealthStatus(const std::shared_ptr<grpc::Channel>& channel, grpc::Status* status) {
  return HealthCheck(channel, "", status);
}

int HealthStatusOf(const std::shared_ptr<grpc::Channel>& channel, const std::string& service) {
  // HealthCheckRequest{service} (field 1, a string shorter than 128 bytes).
  return HealthCheck(channel, std::string("\x0a", 1) + static_cast<char>(service.size()) + service,
                     nullptr);
}

std::vector<std::string> ReflectedServices(const std::shared_ptr<grpc::Channel>& channel) {
  // ServerReflectionRequest{list_services = "*"} (field 7, a string).
  const std::string request("\x3a\x01*", 3);
  std::string reply;
  grpc::Status s = RawBidiOnce(
      channel, "/grpc.reflection.v1alpha.ServerReflection/ServerReflectionInfo", request, &reply);
  EXPECT_TRUE(s.ok()) << s.error_message();
  std::vector<std::string> names;
  google::protobuf::UnknownFieldSet response;
  if (!response.ParseFromString(reply)) return names;
  for (int i = 0; i < response.field_count(); ++i) {
    if (response.field(i).number() != 6) continue;  // list_services_response
    google::protobuf::UnknownFieldSet list;
    list.ParseFromString(response.field(i).length_delimited());
    for (int j = 0; j < list.field_count(); ++j) {
      if (list.field(j).number() != 1) continue;  // repeated ServiceResponse service
      google::protobuf::UnknownFieldSet service;
      service.ParseFromString(list.field(j).length_delimited());
      for (int k = 0; k < service.field_count(); ++k) {
        if (service.field(k).number() == 1) names.push_back(service.field(k).length_delimited());
      }
    }
  }
  return names;
}

}  // namespace swingplate::testing
