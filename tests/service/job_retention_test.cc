// Retention of finished jobs against a real in-process server (issue 9.5):
// finished jobs are removed by age and, beyond a total size, the earliest
// finished first; a running job never, however old. Over both job stores.
#include <gtest/gtest.h>

#include <thread>

#include "postgres_cluster.h"
#include "service/job_store.h"
#include "service_test_support.h"

namespace swingplate::testing {
namespace {

using std::chrono::milliseconds;
using std::chrono::seconds;

// 10 points of 5,001 samples x 2 channels: about 820 kB stored.
v1::SubmitJobRequest HistoryJob(const std::string& request_id) {
  v1::SubmitJobRequest request;
  request.set_request_id(request_id);
  v1::Scenario base = ScenarioMessage(0.05);
  base.mutable_solver()->set_step_s(1e-5);
  *request.mutable_sweep() = LinearSweep(base, "stiffness", 1e8, 6e8, 10);
  for (const char* channel : {"t", "N2"}) request.mutable_history()->add_channels(channel);
  return request;
}

v1::SubmitJobRequest EndlessJob(const std::string& request_id) {
  v1::SubmitJobRequest request;
  request.set_request_id(request_id);
  *request.mutable_scenario() = EndlessScenario();
  return request;
}

grpc::Status GetJob(v1::JobService::Stub& jobs, const std::string& job_id, v1::Job* job) {
  v1::GetJobRequest get;
  get.set_job_id(job_id);
  grpc::ClientContext context;
  return jobs.GetJob(&context, get, job);
}

v1::Job Submit(v1::JobService::Stub& jobs, const v1::SubmitJobRequest& request) {
  v1::Job job;
  grpc::ClientContext context;
  EXPECT_TRUE(jobs.SubmitJob(&context, request, &job).ok());
  return job;
}

v1::Job SubmitAndWait(v1::JobService::Stub& jobs, const v1::SubmitJobRequest& request) {
  v1::Job job = Submit(jobs, request);
  const auto until = std::chrono::steady_clock::now() + seconds(120);
  while (!service::IsTerminal(job.state()) && std::chrono::steady_clock::now() < until) {
    std::this_thread::sleep_for(milliseconds(20));
    EXPECT_TRUE(GetJob(jobs, job.job_id(), &job).ok());
  }
  EXPECT_EQ(job.state(), v1::JOB_STATE_SUCCEEDED);
  return job;
}

std::vector<std::string> ListedRequestIds(v1::JobService::Stub& jobs) {
  v1::ListJobsResponse response;
  grpc::ClientContext context;
  EXPECT_TRUE(jobs.ListJobs(&context, v1::ListJobsRequest(), &response).ok());
  std::vector<std::string> ids;
  for (const v1::Job& job : response.jobs()) ids.push_back(job.request_id());
  return ids;
}

// Polls until `done` (generous: the machine is loaded).
template <typename Done>
bool Eventually(Done done) {
  const auto until = std::chrono::steady_clock::now() + seconds(60);
  while (!done()) {
    if (std::chrono::steady_clock::now() > until) return false;
    std::this_thread::sleep_for(milliseconds(50));
  }
  return true;
}

class JobRetentionTest : public ::testing::TestWithParam<StoreKind> {};

TEST_P(JobRetentionTest, BeyondTheSizeTheEarliestFinishedGoFirstNeverARunningJob) {
  service::ServerOptions options = InProcessServer::Options();
  options.job_retention.max_age_s = 0;
  options.job_retention.max_bytes = 2'000'000;
  std::unique_ptr<InProcessServer> started = ServerOnStore(GetParam(), options);
  if (!started) GTEST_SKIP() << "no PostgreSQL (SWINGPLATE_SKIP_POSTGRES)";
  InProcessServer& server = *started;
  const v1::Job running = Submit(server.jobs(), EndlessJob("running"));
  const v1::Job a = SubmitAndWait(server.jobs(), HistoryJob("a"));
  SubmitAndWait(server.jobs(), HistoryJob("b"));
  // Two jobs (1.6 MB) fit; the third makes 2.5 MB: "a" goes.
  EXPECT_EQ(ListedRequestIds(server.jobs()), (std::vector<std::string>{"running", "a", "b"}));
  SubmitAndWait(server.jobs(), HistoryJob("c"));
  EXPECT_TRUE(Eventually([&] { return ListedRequestIds(server.jobs()).size() == 3; }));
  EXPECT_EQ(ListedRequestIds(server.jobs()), (std::vector<std::string>{"running", "b", "c"}));
  v1::Job job;
  EXPECT_EQ(GetJob(server.jobs(), a.job_id(), &job).error_code(), grpc::StatusCode::NOT_FOUND);
  ASSERT_TRUE(GetJob(server.jobs(), running.job_id(), &job).ok());
  EXPECT_EQ(job.state(), v1::JOB_STATE_RUNNING);
}

TEST_P(JobRetentionTest, FinishedJobsOlderThanTheAgeAreRemovedRunningOnesStay) {
  service::ServerOptions options = InProcessServer::Options();
  options.job_retention.max_age_s = 1;
  std::unique_ptr<InProcessServer> started = ServerOnStore(GetParam(), options);
  if (!started) GTEST_SKIP() << "no PostgreSQL (SWINGPLATE_SKIP_POSTGRES)";
  InProcessServer& server = *started;
  const v1::Job running = Submit(server.jobs(), EndlessJob("running"));
  v1::SubmitJobRequest quick;
  quick.set_request_id("quick");
  *quick.mutable_scenario() = ScenarioMessage(0.01);
  const v1::Job finished = SubmitAndWait(server.jobs(), quick);
  v1::Job job;
  EXPECT_TRUE(Eventually([&] {
    return GetJob(server.jobs(), finished.job_id(), &job).error_code() ==
           grpc::StatusCode::NOT_FOUND;
  }));
  // The running job is older than the age by now and stays.
  ASSERT_TRUE(GetJob(server.jobs(), running.job_id(), &job).ok());
  EXPECT_EQ(job.state(), v1::JOB_STATE_RUNNING);
  const double now =
      std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
  EXPECT_LT(job.started_unix_s(), now - 1.0);
  EXPECT_EQ(ListedRequestIds(server.jobs()), (std::vector<std::string>{"running"}));
}

INSTANTIATE_TEST_SUITE_P(Stores, JobRetentionTest,
                         ::testing::Values(StoreKind::kSqlite, StoreKind::kPostgres), StoreName);

}  // namespace
}  // namespace swingplate::testing
