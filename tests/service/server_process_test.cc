// The real swingplate-server binary as a child process: health and
// reflection, graceful drain on SIGTERM, jobs surviving kill -9 and a restart,
// and bounded memory under a stalled reader.
#include <gtest/gtest.h>
#include <signal.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <iterator>
#include <map>
#include <thread>

#include "convert/scenario_conversion.h"
#include "service/job_store.h"
#include "service/service_limits.h"
#include "service_test_support.h"

namespace swingplate::testing {
namespace {

using std::chrono::milliseconds;
using std::chrono::seconds;

TEST(ServerProcessTest, HealthAndReflectionAnswer) {
  TempDir dir;
  ChildServer child({"--db", dir.File("jobs.sqlite"), "--threads", "1"});
  auto channel = Connect(child.port());
  EXPECT_EQ(HealthStatus(channel), 1);  // SERVING
  std::vector<std::string> services = ReflectedServices(channel);
  for (const char* name : {"swingplate.v1.SimulationService", "swingplate.v1.JobService",
                           "grpc.health.v1.Health", "grpc.reflection.v1alpha.ServerReflection"}) {
    EXPECT_NE(std::find(services.begin(), services.end(), name), services.end()) << name;
  }
}

TEST(ServerProcessTest, InProcessServerHasHealthAndReflectionToo) {
  InProcessServer server;
  EXPECT_EQ(HealthStatus(server.stubs().channel), 1);
  std::vector<std::string> services = ReflectedServices(server.stubs().channel);
  EXPECT_NE(std::find(services.begin(), services.end(), "swingplate.v1.SimulationService"),
            services.end());
}

TEST(ServerProcessTest, SigtermReportsNotServingFinishesCallsAndExitsZero) {
  if (kSanitizedBuild)
    GTEST_SKIP() << "the run must finish within a grace period sized for Release speed";
  TempDir dir;
  ChildServer child({"--db", dir.File("jobs.sqlite"), "--drain-delay", "1", "--grace", "20"});
  auto channel = Connect(child.port());
  Stubs stubs(channel);
  ASSERT_EQ(HealthStatus(channel), 1);
  // A call in progress when the signal arrives still completes.
  v1::SimulateRequest request;
  *request.mutable_scenario() = ScenarioMessage(190);  // ~760,000 steps: about a second
  request.mutable_scenario()->mutable_model()->set_friction_radius_m(0);
  request.mutable_scenario()->mutable_solver()->set_step_s(2.5e-4);
  request.mutable_history()->add_channels("t");
  StreamRecord stream;
  std::thread reader([&] { stream = ReadSimulate(*stubs.sim, request); });
  std::this_thread::sleep_for(milliseconds(50));
  child.Signal(SIGTERM);
  int health = 1;
  const auto until = std::chrono::steady_clock::now() + seconds(5);
  while (health == 1 && std::chrono::steady_clock::now() < until) {
    health = HealthStatus(channel);
    std::this_thread::sleep_for(milliseconds(10));
  }
  EXPECT_EQ(health, 2);  // NOT_SERVING during the drain delay
  reader.join();
  EXPECT_TRUE(stream.status.ok()) << stream.status.error_message();
  ASSERT_TRUE(stream.summary.has_value());
  EXPECT_NEAR(stream.summary->stats().final_time_s(), 190, 1e-6);
  EXPECT_EQ(stream.SampleCount(), stream.summary->stats().steps() + 1);
  EXPECT_EQ(child.Wait(), 0);
}

TEST(ServerProcessTest, TlsWithCertificateAndKeyFiles) {
  TempDir dir;
  const std::string cert = dir.File("cert.pem"), key = dir.File("key.pem");
  const std::string command =
      "openssl req -x509 -newkey rsa:2048 -nodes -days 1 -subj /CN=localhost "
      "-addext subjectAltName=DNS:localhost,IP:127.0.0.1 -keyout " +
      key + " -out " + cert + " > /dev/null 2>&1";
  if (std::system(command.c_str()) != 0) GTEST_SKIP() << "openssl could not make a certificate";
  ChildServer child({"--db", dir.File("jobs.sqlite"), "--tls-cert", cert, "--tls-key", key});
  std::ifstream in(cert);
  const std::string pem((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  grpc::SslCredentialsOptions ssl;
  ssl.pem_root_certs = pem;
  grpc::ChannelArguments args;
  args.SetSslTargetNameOverride("localhost");
  auto secure = grpc::CreateCustomChannel("127.0.0.1:" + std::to_string(child.port()),
                                          grpc::SslCredentials(ssl), args);
  v1::ModelInfo info;
  grpc::ClientContext c1;
  c1.set_deadline(std::chrono::system_clock::now() + seconds(10));
  const grpc::Status ok = v1::SimulationService::NewStub(secure)->GetModelInfo(&c1, {}, &info);
  EXPECT_TRUE(ok.ok()) << ok.error_message();
  EXPECT_GT(info.channels_size(), 0);
  // A plaintext client cannot talk to it.
  grpc::ClientContext c2;
  c2.set_deadline(std::chrono::system_clock::now() + seconds(5));
  EXPECT_FALSE(
      v1::SimulationService::NewStub(Connect(child.port()))->GetModelInfo(&c2, {}, &info).ok());
}

v1::SubmitJobRequest SlowSweepJob(const std::string& id, int points) {
  v1::SubmitJobRequest request;
  request.set_request_id(id);
  v1::Scenario base = ScenarioMessage(30);  // 30,000 frictionless steps per point
  base.mutable_model()->set_friction_radius_m(0);
  *request.mutable_sweep() =
      LinearSweep(base, "stiffness", 1e8, 6e8, static_cast<uint32_t>(points));
  return request;
}

v1::Job GetJob(v1::JobService::Stub& jobs, const std::string& id) {
  v1::GetJobRequest request;
  request.set_job_id(id);
  v1::Job job;
  grpc::ClientContext context;
  EXPECT_TRUE(jobs.GetJob(&context, request, &job).ok());
  return job;
}

std::map<uint64_t, v1::PointResult> AllResults(v1::JobService::Stub& jobs, const std::string& id) {
  std::map<uint64_t, v1::PointResult> out;
  v1::GetJobResultsRequest request;
  request.set_job_id(id);
  for (;;) {
    v1::GetJobResultsResponse page;
    grpc::ClientContext context;
    EXPECT_TRUE(jobs.GetJobResults(&context, request, &page).ok());
    for (const v1::PointResult& r : page.results()) EXPECT_TRUE(out.emplace(r.index(), r).second);
    if (page.next_index() == 0) return out;
    request.set_start_index(page.next_index());
  }
}

TEST(ServerProcessTest, JobsSurviveKillMinus9AndRestart) {
  TempDir dir;
  const std::string db = dir.File("jobs.sqlite");
  std::string finished_id, unfinished_id;
  std::map<uint64_t, v1::PointResult> finished_before, partial_before;
  {
    ChildServer child({"--db", db, "--threads", "2"});
    Stubs stubs(Connect(child.port()));
    v1::Job job;
    grpc::ClientContext c1;
    ASSERT_TRUE(stubs.jobs->SubmitJob(&c1, SlowSweepJob("finished", 2), &job).ok());
    finished_id = job.job_id();
    while (GetJob(*stubs.jobs, finished_id).state() != v1::JOB_STATE_SUCCEEDED) {
      std::this_thread::sleep_for(milliseconds(10));
    }
    finished_before = AllResults(*stubs.jobs, finished_id);
    ASSERT_EQ(finished_before.size(), 2u);

    grpc::ClientContext c2;
    ASSERT_TRUE(stubs.jobs->SubmitJob(&c2, SlowSweepJob("unfinished", 24), &job).ok());
    unfinished_id = job.job_id();
    while (GetJob(*stubs.jobs, unfinished_id).progress().done() < 3) {
      std::this_thread::sleep_for(milliseconds(5));
    }
    child.Signal(SIGKILL);
    EXPECT_EQ(child.Wait(), 128 + SIGKILL);
  }
  {
    // What was committed before the kill: at least the 3 points seen done.
    ChildServer child({"--db", db, "--threads", "2"});
    Stubs stubs(Connect(child.port()));
    EXPECT_EQ(GetJob(*stubs.jobs, finished_id).state(), v1::JOB_STATE_SUCCEEDED);
    const auto finished_after = AllResults(*stubs.jobs, finished_id);
    ASSERT_EQ(finished_after.size(), 2u);
    for (const auto& [index, r] : finished_before) {
      EXPECT_EQ(finished_after.at(index).SerializeAsString(), r.SerializeAsString());
    }
    // The unfinished job resumes by itself and completes; resubmitting it
    // (same request_id) does not start it twice.
    v1::Job again;
    grpc::ClientContext c3;
    ASSERT_TRUE(stubs.jobs->SubmitJob(&c3, SlowSweepJob("unfinished", 24), &again).ok());
    EXPECT_EQ(again.job_id(), unfinished_id);
    const auto until = std::chrono::steady_clock::now() + seconds(60);
    while (!service::IsTerminal(GetJob(*stubs.jobs, unfinished_id).state()) &&
           std::chrono::steady_clock::now() < until) {
      std::this_thread::sleep_for(milliseconds(20));
    }
    const v1::Job done = GetJob(*stubs.jobs, unfinished_id);
    EXPECT_EQ(done.state(), v1::JOB_STATE_SUCCEEDED);
    EXPECT_EQ(done.progress().done(), 24u);
    const auto results = AllResults(*stubs.jobs, unfinished_id);
    ASSERT_EQ(results.size(), 24u);  // every point once
    for (uint64_t i : {uint64_t{0}, uint64_t{23}}) {
      v1::Scenario expected = SlowSweepJob("x", 24).sweep().base();
      expected.mutable_model()->set_stiffness_n_per_m(results.at(i).parameters(0).value());
      EXPECT_TRUE(
          SameSummary(results.at(i).summary(), convert::ToMessage(RunInLibrary(expected).summary)));
    }
  }
}

TEST(ServerProcessTest, StalledReaderDoesNotGrowServerMemory) {
  if (kSanitizedBuild) GTEST_SKIP() << "RSS bounds do not hold under a sanitizer";
  TempDir dir;
  ChildServer child({"--db", dir.File("jobs.sqlite")});
  Stubs stubs(Connect(child.port()));
  {  // warm up allocator and channel
    v1::SimulateRequest small;
    *small.mutable_scenario() = ScenarioMessage(1);
    ASSERT_TRUE(ReadSimulate(*stubs.sim, small).status.ok());
  }
  const uint64_t before = child.ResidentBytes();
  v1::SimulateRequest big;
  *big.mutable_scenario() = ScenarioMessage(190);  // 190,001 samples x 39 channels: 59 MB
  big.mutable_scenario()->mutable_model()->set_friction_radius_m(0);
  grpc::ClientContext context;
  auto reader = stubs.sim->Simulate(&context, big);
  v1::SimulateResponse response;
  ASSERT_TRUE(reader->Read(&response));
  std::this_thread::sleep_for(milliseconds(2000));  // the whole run takes < 1 s unthrottled
  const uint64_t stalled = child.ResidentBytes();
  EXPECT_LT(stalled, before + (24u << 20)) << "RSS grew from " << before << " to " << stalled;
  uint64_t samples = 0;
  while (reader->Read(&response)) samples += response.has_batch() ? response.batch().count() : 0;
  EXPECT_TRUE(reader->Finish().ok());
  EXPECT_EQ(samples, 190001u);
}

// The stated memory bound (service_limits.h, docker/README.md): a worker's
// run holds at most kRunBytesPerStep bytes per step of its summary series
// plus kWorkerOverheadBytes, at every max_samples_per_call. Two workers, two
// concurrent runs at the limit (RK4 and DP45), summary only: the server's
// peak RSS grows by less than two workers' bound.
TEST(ServerProcessTest, RunsAtTheSampleLimitStayWithinTheStatedMemoryPerWorker) {
  if (kSanitizedBuild) GTEST_SKIP() << "RSS bounds do not hold under a sanitizer";
  constexpr uint64_t kLimit = 2'000'000;
  TempDir dir;
  ChildServer child({"--db", dir.File("jobs.sqlite"), "--threads", "2", "--max-samples-per-call",
                     std::to_string(kLimit)});
  Stubs stubs(Connect(child.port()));
  v1::Scenario rk4 = ScenarioMessage(19.99);  // 1,999,000 steps of 1e-5 s
  rk4.mutable_model()->set_friction_radius_m(0);
  rk4.mutable_solver()->set_step_s(1e-5);
  v1::Scenario dp45 = ScenarioMessage(200);  // stops at its budget, the limit
  dp45.mutable_model()->set_friction_radius_m(0);
  dp45.mutable_solver()->set_integrator(v1::INTEGRATOR_DORMAND_PRINCE_45);
  dp45.mutable_solver()->set_max_step_s(1e-4);
  dp45.mutable_solver()->set_relative_tolerance(1e-13);
  dp45.mutable_solver()->set_absolute_tolerance(1e-15);
  {  // warm up allocator and channel
    v1::EvaluateRequest small;
    *small.add_scenarios() = ScenarioMessage(1);
    v1::EvaluateResponse response;
    grpc::ClientContext context;
    ASSERT_TRUE(stubs.sim->Evaluate(&context, small, &response).ok());
  }
  const uint64_t before = child.PeakResidentBytes();
  std::vector<v1::RunStatus> statuses(2);
  std::vector<std::thread> calls;
  for (int i = 0; i < 2; ++i) {
    calls.emplace_back([&, i] {
      v1::EvaluateRequest request;
      *request.add_scenarios() = i == 0 ? rk4 : dp45;
      v1::EvaluateResponse response;
      grpc::ClientContext context;
      if (stubs.sim->Evaluate(&context, request, &response).ok() && response.results_size() == 1) {
        statuses[i] = response.results(0).summary().status();
      }
    });
  }
  for (std::thread& t : calls) t.join();
  EXPECT_EQ(statuses[0], v1::RUN_STATUS_OK);
  EXPECT_EQ(statuses[1], v1::RUN_STATUS_STEP_LIMIT);
  const uint64_t growth = child.PeakResidentBytes() - before;
  const uint64_t bound = 2 * (service::kRunBytesPerStep * kLimit + service::kWorkerOverheadBytes);
  EXPECT_LT(growth, bound) << "peak RSS grew by " << growth << " bytes, bound " << bound;
  std::cout << "peak RSS growth " << growth / 1e6 << " MB for two runs of " << kLimit
            << " steps (bound " << bound / 1e6 << " MB)\n";
}

}  // namespace
}  // namespace swingplate::testing
