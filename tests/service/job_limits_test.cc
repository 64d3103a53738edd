// Job limits against a real in-process server (issue 9.1): a job's histories
// count against max_samples_per_call and its stored bytes against the per-job
// and total storage quotas, checked at SubmitJob by the bound of job_cost.h
// before anything is stored; a job over max_job_wall_s ends FAILED with its
// finished points kept. The flags reach ModelInfo.limits of the real binary.
#include <gtest/gtest.h>

#include <set>
#include <thread>

#include "service/job_store.h"
#include "service_test_support.h"

namespace swingplate::testing {
namespace {

using std::chrono::milliseconds;
using std::chrono::seconds;

// 0.05 s at steps of 1e-5 s: 5,001 samples per point.
constexpr uint64_t kSamplesPerPoint = 5001;

v1::SubmitJobRequest HistoryJob(const std::string& request_id, uint32_t points,
                                uint64_t max_samples = 0) {
  v1::SubmitJobRequest request;
  request.set_request_id(request_id);
  v1::Scenario base = ScenarioMessage(0.05);
  base.mutable_solver()->set_step_s(1e-5);
  *request.mutable_sweep() = LinearSweep(base, "stiffness", 1e8, 6e8, points);
  for (const char* channel : {"t", "N2"}) request.mutable_history()->add_channels(channel);
  request.mutable_history()->set_max_samples(max_samples);
  return request;
}

grpc::Status Submit(v1::JobService::Stub& jobs, const v1::SubmitJobRequest& request, v1::Job* job) {
  grpc::ClientContext context;
  return jobs.SubmitJob(&context, request, job);
}

v1::Job WaitUntilFinished(v1::JobService::Stub& jobs, const std::string& job_id) {
  v1::Job job;
  const auto until = std::chrono::steady_clock::now() + seconds(120);
  do {
    std::this_thread::sleep_for(milliseconds(20));
    v1::GetJobRequest get;
    get.set_job_id(job_id);
    grpc::ClientContext context;
    EXPECT_TRUE(jobs.GetJob(&context, get, &job).ok());
  } while (!service::IsTerminal(job.state()) && std::chrono::steady_clock::now() < until);
  return job;
}

std::vector<v1::PointResult> Results(v1::JobService::Stub& jobs, const std::string& job_id) {
  std::vector<v1::PointResult> out;
  uint64_t start = 0;
  do {
    v1::GetJobResultsRequest request;
    request.set_job_id(job_id);
    request.set_start_index(start);
    v1::GetJobResultsResponse response;
    grpc::ClientContext context;
    EXPECT_TRUE(jobs.GetJobResults(&context, request, &response).ok());
    for (const v1::PointResult& r : response.results()) out.push_back(r);
    start = response.next_index();
  } while (start != 0);
  return out;
}

size_t JobCount(v1::JobService::Stub& jobs) {
  v1::ListJobsRequest request;
  v1::ListJobsResponse response;
  grpc::ClientContext context;
  EXPECT_TRUE(jobs.ListJobs(&context, request, &response).ok());
  return static_cast<size_t>(response.jobs_size());
}

std::unique_ptr<InProcessServer> ServerWith(void (*set)(service::ServiceLimits*)) {
  service::ServerOptions options = InProcessServer::Options();
  set(&options.limits);
  return std::make_unique<InProcessServer>(options);
}

TEST(JobLimitsTest, HistoriesCountAgainstTheSampleLimitBeforeAnythingIsStored) {
  auto server = ServerWith([](service::ServiceLimits* l) { l->max_samples_per_call = 100'000; });
  v1::Job job;
  // 40 x 5,001 samples: over the limit (by point 20 already); refused, and
  // no job is stored.
  const grpc::Status refused = Submit(server->jobs(), HistoryJob("forty", 40), &job);
  ExpectQuotaFailure(refused, "max_samples_per_call");
  EXPECT_NE(refused.error_message().find("samples in the first 20 of 40 points"), std::string::npos)
      << refused.error_message();
  EXPECT_EQ(JobCount(server->jobs()), 0u);

  // 40 x at most 1,000 samples fits; the histories stored are within the bound.
  ASSERT_TRUE(Submit(server->jobs(), HistoryJob("forty-bounded", 40, 1000), &job).ok());
  EXPECT_EQ(WaitUntilFinished(server->jobs(), job.job_id()).state(), v1::JOB_STATE_SUCCEEDED);
  uint64_t samples = 0;
  const std::vector<v1::PointResult> results = Results(server->jobs(), job.job_id());
  ASSERT_EQ(results.size(), 40u);
  for (const v1::PointResult& r : results) {
    EXPECT_LE(r.history().samples().count(), 1000u);
    samples += r.history().samples().count();
  }
  EXPECT_EQ(samples, 40u * 834);  // decimation 6 (history_layout.h)

  // 10 whole histories (the runs' own length bounds them: 50,010 samples).
  ASSERT_TRUE(Submit(server->jobs(), HistoryJob("ten", 10), &job).ok());
  EXPECT_EQ(WaitUntilFinished(server->jobs(), job.job_id()).state(), v1::JOB_STATE_SUCCEEDED);
  samples = 0;
  for (const v1::PointResult& r : Results(server->jobs(), job.job_id())) {
    samples += r.history().samples().count();
  }
  EXPECT_EQ(samples, 10 * kSamplesPerPoint);
}

TEST(JobLimitsTest, AJobOverThePerJobStorageQuotaIsRefused) {
  // 10 points x (16 KiB + 5,001 x 2 x 8 B) = about 960 kB.
  auto server = ServerWith([](service::ServiceLimits* l) { l->max_job_bytes = 900'000; });
  v1::Job job;
  const grpc::Status refused = Submit(server->jobs(), HistoryJob("big", 10), &job);
  ExpectQuotaFailure(refused, "max_job_bytes");
  EXPECT_NE(refused.error_message().find("limit 900000"), std::string::npos)
      << refused.error_message();
  EXPECT_EQ(JobCount(server->jobs()), 0u);
  ASSERT_TRUE(Submit(server->jobs(), HistoryJob("smaller", 8), &job).ok());
  EXPECT_EQ(WaitUntilFinished(server->jobs(), job.job_id()).state(), v1::JOB_STATE_SUCCEEDED);
}

TEST(JobLimitsTest, TheTotalQuotaCountsWhatIsStored) {
  auto server = ServerWith([](service::ServiceLimits* l) { l->max_stored_job_bytes = 1'500'000; });
  v1::Job first, second;
  ASSERT_TRUE(Submit(server->jobs(), HistoryJob("first", 10), &first).ok());
  EXPECT_EQ(WaitUntilFinished(server->jobs(), first.job_id()).state(), v1::JOB_STATE_SUCCEEDED);
  // The first job holds about 800 kB; the second may need 960 kB more.
  const grpc::Status refused = Submit(server->jobs(), HistoryJob("second", 10), &second);
  ExpectQuotaFailure(refused, "max_stored_job_bytes");
  EXPECT_EQ(JobCount(server->jobs()), 1u);
  // A small one still fits.
  ASSERT_TRUE(Submit(server->jobs(), HistoryJob("third", 2), &second).ok());
}

TEST(JobLimitsTest, AJobOverItsWallTimeFailsAndKeepsItsFinishedPoints) {
  auto server = ServerWith([](service::ServiceLimits* l) { l->max_job_wall_s = 1.0; });
  v1::SubmitJobRequest request;
  request.set_request_id("slow");
  v1::SweepSpec* sweep = request.mutable_sweep();
  // Two quick points, then two that would run for minutes (window: 3 at a time).
  for (int i = 0; i < 2; ++i) *sweep->add_scenarios() = ScenarioMessage(0.01);
  for (int i = 0; i < 2; ++i) *sweep->add_scenarios() = EndlessScenario();
  v1::Job job;
  ASSERT_TRUE(Submit(server->jobs(), request, &job).ok());
  job = WaitUntilFinished(server->jobs(), job.job_id());
  EXPECT_EQ(job.state(), v1::JOB_STATE_FAILED);
  EXPECT_NE(job.error().find("max_job_wall_s"), std::string::npos) << job.error();
  EXPECT_NE(job.error().find("limit 1 s"), std::string::npos) << job.error();
  EXPECT_EQ(job.progress().done(), 2u);
  std::set<uint64_t> indices;
  for (const v1::PointResult& r : Results(server->jobs(), job.job_id())) indices.insert(r.index());
  EXPECT_EQ(indices, (std::set<uint64_t>{0, 1}));
  // The workers are free again: the endless points were stopped.
  EXPECT_TRUE(server->WaitUntilIdle(seconds(30)));
}

TEST(JobLimitsTest, TheServerFlagsAreReportedInModelInfo) {
  TempDir dir;
  ChildServer server({"--db", dir.File("jobs.sqlite"), "--max-job-bytes", "123456",
                      "--max-stored-job-bytes", "7654321", "--max-job-wall-time", "42.5"});
  Stubs stubs(Connect(server.port()));
  v1::ModelInfo info;
  grpc::ClientContext context;
  ASSERT_TRUE(stubs.sim->GetModelInfo(&context, v1::GetModelInfoRequest(), &info).ok());
  EXPECT_EQ(info.limits().max_job_bytes(), 123456u);
  EXPECT_EQ(info.limits().max_stored_job_bytes(), 7654321u);
  EXPECT_EQ(info.limits().max_job_wall_s(), 42.5);
}

}  // namespace
}  // namespace swingplate::testing
