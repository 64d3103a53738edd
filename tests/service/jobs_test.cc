// JobService against an in-process server: submit (idempotent on
// request_id), watch (resumable), results and job lists (paged), cancel,
// errors and the concurrent-jobs limit; each over both job stores (SQLite
// and PostgreSQL, postgres_cluster.h).
#include <gtest/gtest.h>

#include <set>
#include <thread>

#include "convert/scenario_conversion.h"
#include "postgres_cluster.h"
#include "service/stream_gauges.h"
#include "service_test_support.h"

namespace swingplate::testing {
namespace {

v1::SubmitJobRequest SweepJob(const std::string& request_id, int points, double final_time = 0.05) {
  v1::SubmitJobRequest request;
  request.set_request_id(request_id);
  request.set_label("label-" + request_id);
  *request.mutable_sweep() = LinearSweep(ScenarioMessage(final_time), "stiffness", 1e8, 6e8,
                                         static_cast<uint32_t>(points));
  return request;
}

grpc::Status Submit(v1::JobService::Stub& jobs, const v1::SubmitJobRequest& request, v1::Job* job) {
  grpc::ClientContext context;
  return jobs.SubmitJob(&context, request, job);
}

struct Watched {
  grpc::Status status;
  std::vector<v1::JobUpdate> updates;
  std::vector<v1::PointResult> results;
};

Watched Watch(v1::JobService::Stub& jobs, const std::string& job_id, uint64_t from = 0) {
  Watched out;
  v1::WatchJobRequest request;
  request.set_job_id(job_id);
  request.set_from_index(from);
  grpc::ClientContext context;
  context.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(60));
  auto reader = jobs.WatchJob(&context, request);
  v1::JobUpdate update;
  while (reader->Read(&update)) {
    out.updates.push_back(update);
    if (update.has_result()) out.results.push_back(update.result());
  }
  out.status = reader->Finish();
  return out;
}

class JobsTest : public ::testing::TestWithParam<StoreKind> {
 protected:
  void SetUp() override {
    server_ = ServerOnStore(GetParam(), InProcessServer::Options());
    if (!server_) GTEST_SKIP() << "no PostgreSQL (SWINGPLATE_SKIP_POSTGRES)";
  }
  v1::JobService::Stub& jobs() { return server_->jobs(); }
  std::unique_ptr<InProcessServer> server_;
};

TEST_P(JobsTest, SubmitWatchAndFetchResults) {
  const v1::SubmitJobRequest request = SweepJob("sweep-a", 5);
  v1::Job job;
  ASSERT_TRUE(Submit(jobs(), request, &job).ok());
  EXPECT_FALSE(job.job_id().empty());
  EXPECT_EQ(job.request_id(), "sweep-a");
  EXPECT_EQ(job.label(), "label-sweep-a");
  EXPECT_EQ(job.progress().total(), 5u);
  EXPECT_GT(job.created_unix_s(), 1.6e9);

  const Watched watched = Watch(jobs(), job.job_id());
  ASSERT_TRUE(watched.status.ok()) << watched.status.error_message();
  ASSERT_EQ(watched.results.size(), 5u);
  EXPECT_FALSE(watched.updates.front().has_result());
  EXPECT_EQ(watched.updates.back().job().state(), v1::JOB_STATE_SUCCEEDED);
  std::set<uint64_t> indices, arrivals;
  for (const v1::JobUpdate& u : watched.updates) {
    if (!u.has_result()) continue;
    indices.insert(u.result().index());
    arrivals.insert(u.result_index());
  }
  EXPECT_EQ(indices, (std::set<uint64_t>{0, 1, 2, 3, 4}));
  EXPECT_EQ(arrivals, (std::set<uint64_t>{0, 1, 2, 3, 4}));

  v1::Job done;
  v1::GetJobRequest get;
  get.set_job_id(job.job_id());
  grpc::ClientContext c1;
  ASSERT_TRUE(jobs().GetJob(&c1, get, &done).ok());
  EXPECT_EQ(done.state(), v1::JOB_STATE_SUCCEEDED);
  EXPECT_EQ(done.progress().done(), 5u);
  EXPECT_GE(done.finished_unix_s(), done.started_unix_s());
  EXPECT_GE(done.started_unix_s(), done.created_unix_s());

  // Results by point index, two pages.
  v1::GetJobResultsRequest results;
  results.set_job_id(job.job_id());
  results.set_page_size(3);
  v1::GetJobResultsResponse page1, page2;
  grpc::ClientContext c2, c3;
  ASSERT_TRUE(jobs().GetJobResults(&c2, results, &page1).ok());
  ASSERT_EQ(page1.results_size(), 3);
  EXPECT_EQ(page1.next_index(), 3u);
  results.set_start_index(page1.next_index());
  ASSERT_TRUE(jobs().GetJobResults(&c3, results, &page2).ok());
  ASSERT_EQ(page2.results_size(), 2);
  EXPECT_EQ(page2.next_index(), 0u);
  EXPECT_EQ(page2.job().state(), v1::JOB_STATE_SUCCEEDED);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(page1.results(i).index(), static_cast<uint64_t>(i));
  for (int i = 0; i < 2; ++i) EXPECT_EQ(page2.results(i).index(), static_cast<uint64_t>(3 + i));
  // A stored result is the point's in-library summary.
  const v1::PointResult& p4 = page2.results(1);
  v1::Scenario expected = request.sweep().base();
  expected.mutable_model()->set_stiffness_n_per_m(p4.parameters(0).value());
  EXPECT_EQ(p4.parameters(0).value(), 6e8);
  EXPECT_TRUE(SameSummary(p4.summary(), convert::ToMessage(RunInLibrary(expected).summary)));

  // Watching again from result 3 sends exactly the results 3 and 4.
  const Watched tail = Watch(jobs(), job.job_id(), 3);
  ASSERT_TRUE(tail.status.ok());
  ASSERT_EQ(tail.results.size(), 2u);
  EXPECT_EQ(tail.updates[1].result_index(), 3u);
  EXPECT_EQ(tail.updates[2].result_index(), 4u);
}

TEST_P(JobsTest, SubmittingTheSameRequestIdTwiceRunsOnce) {
  const v1::SubmitJobRequest request = SweepJob("twice", 3);
  v1::Job first, second;
  ASSERT_TRUE(Submit(jobs(), request, &first).ok());
  ASSERT_TRUE(Watch(jobs(), first.job_id()).status.ok());
  ASSERT_TRUE(Submit(jobs(), request, &second).ok());
  EXPECT_EQ(second.job_id(), first.job_id());
  EXPECT_EQ(second.created_unix_s(), first.created_unix_s());
  EXPECT_EQ(second.state(), v1::JOB_STATE_SUCCEEDED);  // the existing job, not a new run
  EXPECT_EQ(Watch(jobs(), first.job_id()).results.size(), 3u);
  v1::ListJobsResponse list;
  grpc::ClientContext context;
  ASSERT_TRUE(jobs().ListJobs(&context, v1::ListJobsRequest(), &list).ok());
  EXPECT_EQ(list.jobs_size(), 1);

  v1::SubmitJobRequest different = SweepJob("twice", 4);
  v1::Job third;
  EXPECT_EQ(Submit(jobs(), different, &third).error_code(), grpc::StatusCode::ALREADY_EXISTS);
}

TEST_P(JobsTest, ListJobsPagesAndFilters) {
  std::vector<std::string> ids;
  for (int i = 0; i < 3; ++i) {
    v1::Job job;
    ASSERT_TRUE(Submit(jobs(), SweepJob("list-" + std::to_string(i), 1), &job).ok());
    ASSERT_TRUE(Watch(jobs(), job.job_id()).status.ok());
    ids.push_back(job.job_id());
  }
  v1::ListJobsRequest request;
  request.set_page_size(2);
  v1::ListJobsResponse page1, page2;
  grpc::ClientContext c1, c2;
  ASSERT_TRUE(jobs().ListJobs(&c1, request, &page1).ok());
  ASSERT_EQ(page1.jobs_size(), 2);
  ASSERT_FALSE(page1.next_page_token().empty());
  request.set_page_token(page1.next_page_token());
  ASSERT_TRUE(jobs().ListJobs(&c2, request, &page2).ok());
  ASSERT_EQ(page2.jobs_size(), 1);
  EXPECT_TRUE(page2.next_page_token().empty());
  EXPECT_EQ(page1.jobs(0).job_id(), ids[0]);
  EXPECT_EQ(page1.jobs(1).job_id(), ids[1]);
  EXPECT_EQ(page2.jobs(0).job_id(), ids[2]);

  v1::ListJobsRequest cancelled;
  cancelled.set_state(v1::JOB_STATE_CANCELLED);
  v1::ListJobsResponse none;
  grpc::ClientContext c3;
  ASSERT_TRUE(jobs().ListJobs(&c3, cancelled, &none).ok());
  EXPECT_EQ(none.jobs_size(), 0);

  v1::ListJobsRequest bad;
  bad.set_page_token("not-a-token");
  v1::ListJobsResponse ignored;
  grpc::ClientContext c4;
  ExpectBadRequest(jobs().ListJobs(&c4, bad, &ignored), "page_token");
}

TEST_P(JobsTest, CancelStopsARunningJob) {
  v1::SubmitJobRequest request = SweepJob("endless", 20);
  *request.mutable_sweep()->mutable_base() = EndlessScenario();
  v1::Job job;
  ASSERT_TRUE(Submit(jobs(), request, &job).ok());
  EXPECT_EQ(job.state(), v1::JOB_STATE_RUNNING);
  v1::CancelJobRequest cancel;
  cancel.set_job_id(job.job_id());
  v1::Job cancelled;
  grpc::ClientContext context;
  ASSERT_TRUE(jobs().CancelJob(&context, cancel, &cancelled).ok());
  EXPECT_EQ(cancelled.state(), v1::JOB_STATE_CANCELLED);
  const Watched watched = Watch(jobs(), job.job_id());
  ASSERT_TRUE(watched.status.ok());
  EXPECT_EQ(watched.updates.back().job().state(), v1::JOB_STATE_CANCELLED);
  EXPECT_TRUE(watched.results.empty());
  EXPECT_TRUE(server_->WaitUntilIdle(std::chrono::seconds(5)));

  cancel.set_job_id("job-unknown");
  grpc::ClientContext c2;
  EXPECT_EQ(jobs().CancelJob(&c2, cancel, &cancelled).error_code(), grpc::StatusCode::NOT_FOUND);
}

// Cancelling while points are finishing: the watch that follows and
// GetJobResults agree on the results, every time (a point that completes
// after the cancel is not recorded, so none can slip in after the watch ended).
TEST_P(JobsTest, AfterACancelWatchAndResultsAgree) {
  for (int round = 0; round < 30; ++round) {
    v1::SubmitJobRequest request = SweepJob("race-" + std::to_string(round), 2000, 0.001);
    v1::Job job;
    ASSERT_TRUE(Submit(jobs(), request, &job).ok());
    // A live watcher while the job is cancelled under it.
    Watched watched;
    std::thread watcher([&] { watched = Watch(jobs(), job.job_id()); });
    std::this_thread::sleep_for(std::chrono::microseconds(300 * (round % 10)));
    v1::CancelJobRequest cancel;
    cancel.set_job_id(job.job_id());
    v1::Job cancelled;
    grpc::ClientContext context;
    ASSERT_TRUE(jobs().CancelJob(&context, cancel, &cancelled).ok());
    watcher.join();
    ASSERT_TRUE(watched.status.ok()) << watched.status.error_message();
    EXPECT_TRUE(server_->WaitUntilIdle(std::chrono::seconds(5)));
    std::set<uint32_t> stored;
    v1::GetJobResultsRequest fetch;
    fetch.set_job_id(job.job_id());
    fetch.set_page_size(10000);
    v1::GetJobResultsResponse page;
    grpc::ClientContext c2;
    ASSERT_TRUE(jobs().GetJobResults(&c2, fetch, &page).ok());
    for (const v1::PointResult& r : page.results()) stored.insert(r.index());
    std::set<uint32_t> seen;
    for (const v1::PointResult& r : watched.results) seen.insert(r.index());
    EXPECT_EQ(seen, stored) << "round " << round;
    EXPECT_EQ(watched.results.size(), seen.size()) << "no duplicates";
  }
}

TEST_P(JobsTest, SingleScenarioJob) {
  v1::SubmitJobRequest request;
  request.set_request_id("single");
  *request.mutable_scenario() = ScenarioMessage(0.05);
  request.mutable_history()->add_channels("t");
  v1::Job job;
  ASSERT_TRUE(Submit(jobs(), request, &job).ok());
  const Watched watched = Watch(jobs(), job.job_id());
  ASSERT_EQ(watched.results.size(), 1u);
  EXPECT_EQ(watched.results[0].index(), 0u);
  EXPECT_EQ(watched.results[0].history().samples().count(), 51u);
  EXPECT_TRUE(SameSummary(watched.results[0].summary(),
                          convert::ToMessage(RunInLibrary(request.scenario()).summary)));
}

TEST_P(JobsTest, InvalidJobsAreRejected) {
  v1::Job job;
  v1::SubmitJobRequest no_work;
  no_work.set_request_id("x");
  ExpectBadRequest(Submit(jobs(), no_work, &job), "work");
  ExpectBadRequest(Submit(jobs(), SweepJob("", 2), &job), "request_id");
  v1::SubmitJobRequest bad_axis = SweepJob("bad-axis", 2);
  bad_axis.mutable_sweep()->mutable_axes(0)->set_field("nope");
  ExpectBadRequest(Submit(jobs(), bad_axis, &job), "sweep.axes[0].field");
  v1::SubmitJobRequest bad_scenario;
  bad_scenario.set_request_id("bad-scenario");
  *bad_scenario.mutable_scenario() = ScenarioMessage(0.05);
  bad_scenario.mutable_scenario()->mutable_model()->mutable_plate()->set_mass_kg(-3);
  ExpectBadRequest(Submit(jobs(), bad_scenario, &job), "scenario.model.plate.mass_kg");

  v1::GetJobRequest get;
  get.set_job_id("job-none");
  grpc::ClientContext context;
  EXPECT_EQ(jobs().GetJob(&context, get, &job).error_code(), grpc::StatusCode::NOT_FOUND);
  EXPECT_EQ(Watch(jobs(), "job-none").status.error_code(), grpc::StatusCode::NOT_FOUND);
}

class JobsLimitTest : public ::testing::TestWithParam<StoreKind> {};

TEST_P(JobsLimitTest, ConcurrentJobsLimit) {
  service::ServerOptions options = InProcessServer::Options();
  options.limits.max_concurrent_jobs = 1;
  std::unique_ptr<InProcessServer> started = ServerOnStore(GetParam(), options);
  if (!started) GTEST_SKIP() << "no PostgreSQL (SWINGPLATE_SKIP_POSTGRES)";
  InProcessServer& server = *started;
  v1::SubmitJobRequest endless = SweepJob("endless", 10);
  *endless.mutable_sweep()->mutable_base() = EndlessScenario();
  v1::Job first, second;
  ASSERT_TRUE(Submit(server.jobs(), endless, &first).ok());
  ExpectQuotaFailure(Submit(server.jobs(), SweepJob("second", 1), &second), "max_concurrent_jobs");
  v1::CancelJobRequest cancel;
  cancel.set_job_id(first.job_id());
  grpc::ClientContext context;
  ASSERT_TRUE(server.jobs().CancelJob(&context, cancel, &first).ok());
  // Once the first has ended, the slot is free.
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  grpc::Status s;
  do {
    s = Submit(server.jobs(), SweepJob("second", 1), &second);
    if (s.ok()) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  } while (std::chrono::steady_clock::now() < until);
  EXPECT_TRUE(s.ok()) << s.error_message();
}

// Every WatchJob that ends without a client cancel used to leak its call and
// outlet (a cycle through the outlet's cancel hook, issue 9.4): the outlets
// alive return to their former count once the streams are done.
TEST_P(JobsTest, WatchesThatEndNormallyFreeTheirStreams) {
  using service::StreamGauges;
  v1::Job job;
  ASSERT_TRUE(Submit(jobs(), SweepJob("leak", 2), &job).ok());
  ASSERT_TRUE(Watch(jobs(), job.job_id()).status.ok());  // runs the job to its end
  auto settled = [](int64_t expected) {
    const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(30);
    while (StreamGauges::live_outlets.load() != expected &&
           std::chrono::steady_clock::now() < until) {
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return StreamGauges::live_outlets.load();
  };
  const int64_t before = settled(0);  // 0 unless an earlier test in this process leaked
  for (int i = 0; i < 20; ++i) {
    const Watched watched = Watch(jobs(), job.job_id());
    ASSERT_TRUE(watched.status.ok()) << watched.status.error_message();
    EXPECT_EQ(watched.results.size(), 2u);
  }
  // A watch that ends with an error (no such job) and one of a running job.
  EXPECT_EQ(Watch(jobs(), "job-none").status.error_code(), grpc::StatusCode::NOT_FOUND);
  ASSERT_TRUE(Submit(jobs(), SweepJob("leak-running", 3), &job).ok());
  EXPECT_TRUE(Watch(jobs(), job.job_id()).status.ok());
  EXPECT_EQ(settled(before), before);
}

INSTANTIATE_TEST_SUITE_P(Stores, JobsTest,
                         ::testing::Values(StoreKind::kSqlite, StoreKind::kPostgres), StoreName);
INSTANTIATE_TEST_SUITE_P(Stores, JobsLimitTest,
                         ::testing::Values(StoreKind::kSqlite, StoreKind::kPostgres), StoreName);

}  // namespace
}  // namespace swingplate::testing
