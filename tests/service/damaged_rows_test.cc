// A damaged row in the job database fails only its own job (issue 9.5),
// against a real server process: bad bytes written by the test into one
// result and one job record make GetJob / GetJobResults / WatchJob of those
// jobs answer DATA_LOSS naming them, while ListJobs and the other jobs keep
// working, also after a restart. Over both job stores.
#include <gtest/gtest.h>
#include <signal.h>
#include <sqlite3.h>

#include <string>
#include <thread>

#include "postgres_cluster.h"
#include "service/job_store.h"
#include "service_test_support.h"

namespace swingplate::testing {
namespace {

using std::chrono::milliseconds;
using std::chrono::seconds;

v1::Job SubmitAndWait(v1::JobService::Stub& jobs, const std::string& request_id) {
  v1::SubmitJobRequest request;
  request.set_request_id(request_id);
  *request.mutable_sweep() = LinearSweep(ScenarioMessage(0.05), "stiffness", 1e8, 6e8, 3);
  v1::Job job;
  grpc::ClientContext context;
  EXPECT_TRUE(jobs.SubmitJob(&context, request, &job).ok());
  job = PollUntilJobEnds(jobs, job, seconds(60));
  EXPECT_EQ(job.state(), v1::JOB_STATE_SUCCEEDED);
  return job;
}

// Runs `sql` with $1 = job_id on the database, as another connection would.
void Damage(StoreKind kind, const std::string& db, const std::string& sql,
            const std::string& job_id) {
  if (kind == StoreKind::kPostgres) {
    EXPECT_EQ(PostgresCluster::Exec(db, sql, job_id), 1);
    return;
  }
  sqlite3* handle = nullptr;
  ASSERT_EQ(sqlite3_open(db.c_str(), &handle), SQLITE_OK);
  sqlite3_busy_timeout(handle, 10000);
  sqlite3_stmt* stmt = nullptr;
  ASSERT_EQ(sqlite3_prepare_v2(handle, sql.c_str(), -1, &stmt, nullptr), SQLITE_OK);
  sqlite3_bind_text(stmt, 1, job_id.c_str(), -1, SQLITE_TRANSIENT);
  EXPECT_EQ(sqlite3_step(stmt), SQLITE_DONE) << sqlite3_errmsg(handle);
  EXPECT_EQ(sqlite3_changes(handle), 1);
  sqlite3_finalize(stmt);
  sqlite3_close(handle);
}

grpc::Status GetJob(v1::JobService::Stub& jobs, const std::string& job_id) {
  v1::GetJobRequest request;
  request.set_job_id(job_id);
  v1::Job job;
  grpc::ClientContext context;
  return jobs.GetJob(&context, request, &job);
}

grpc::Status GetResults(v1::JobService::Stub& jobs, const std::string& job_id, int* count) {
  v1::GetJobResultsRequest request;
  request.set_job_id(job_id);
  v1::GetJobResultsResponse response;
  grpc::ClientContext context;
  grpc::Status s = jobs.GetJobResults(&context, request, &response);
  *count = response.results_size();
  return s;
}

grpc::Status Watch(v1::JobService::Stub& jobs, const std::string& job_id) {
  v1::WatchJobRequest request;
  request.set_job_id(job_id);
  grpc::ClientContext context;
  context.set_deadline(std::chrono::system_clock::now() + seconds(60));
  auto reader = jobs.WatchJob(&context, request);
  v1::JobUpdate update;
  while (reader->Read(&update)) {
  }
  return reader->Finish();
}

void ExpectDataLoss(const grpc::Status& s, const std::string& job_id, const std::string& what) {
  EXPECT_EQ(s.error_code(), grpc::StatusCode::DATA_LOSS) << s.error_message();
  EXPECT_NE(s.error_message().find("job " + job_id + " is damaged"), std::string::npos)
      << s.error_message();
  EXPECT_NE(s.error_message().find(what), std::string::npos) << s.error_message();
}

// The damaged jobs fail, the others work, the listing shows all three.
void ExpectOnlyTheDamagedFail(v1::JobService::Stub& jobs, const std::string& bad_result,
                              const std::string& bad_record, const std::string& intact) {
  int count = 0;
  EXPECT_TRUE(GetJob(jobs, bad_result).ok());
  ExpectDataLoss(GetResults(jobs, bad_result, &count), bad_result, "result of point 1");
  ExpectDataLoss(Watch(jobs, bad_result), bad_result, "result of point 1");
  ExpectDataLoss(GetJob(jobs, bad_record), bad_record, "stored record");
  ExpectDataLoss(GetResults(jobs, bad_record, &count), bad_record, "stored record");
  ExpectDataLoss(Watch(jobs, bad_record), bad_record, "stored record");

  EXPECT_TRUE(GetJob(jobs, intact).ok());
  EXPECT_TRUE(GetResults(jobs, intact, &count).ok());
  EXPECT_EQ(count, 3);
  EXPECT_TRUE(Watch(jobs, intact).ok());

  v1::ListJobsResponse list;
  grpc::ClientContext context;
  ASSERT_TRUE(jobs.ListJobs(&context, v1::ListJobsRequest(), &list).ok());
  ASSERT_EQ(list.jobs_size(), 3);
  EXPECT_EQ(list.jobs(0).job_id(), bad_result);
  EXPECT_TRUE(list.jobs(0).error().empty());
  EXPECT_EQ(list.jobs(1).job_id(), bad_record);
  EXPECT_EQ(list.jobs(1).request_id(), "b");
  EXPECT_EQ(list.jobs(1).state(), v1::JOB_STATE_SUCCEEDED);
  EXPECT_NE(list.jobs(1).error().find("is damaged"), std::string::npos) << list.jobs(1).error();
  EXPECT_EQ(list.jobs(2).job_id(), intact);
}

class DamagedRowsTest : public ::testing::TestWithParam<StoreKind> {};

TEST_P(DamagedRowsTest, ADamagedRowFailsOnlyItsOwnJob) {
  TempDir dir;
  const std::string db = JobDatabase(GetParam(), dir.File("jobs.sqlite"));
  if (db.empty()) GTEST_SKIP() << "no PostgreSQL (SWINGPLATE_SKIP_POSTGRES)";
  // 0xff: field 31 of wire type 7, which no protobuf parser accepts.
  const std::string bad =
      GetParam() == StoreKind::kPostgres ? "'\\xffffffff'::bytea" : "X'ffffffff'";
  auto server = std::make_unique<ChildServer>(std::vector<std::string>{"--db", db});
  std::string a, b, c;
  {
    Stubs stubs(Connect(server->port()));
    a = SubmitAndWait(*stubs.jobs, "a").job_id();
    b = SubmitAndWait(*stubs.jobs, "b").job_id();
    c = SubmitAndWait(*stubs.jobs, "c").job_id();
    Damage(GetParam(), db,
           "UPDATE results SET result = " + bad + " WHERE job_id = $1 AND point_index = 1", a);
    Damage(GetParam(), db, "UPDATE jobs SET job = " + bad + " WHERE job_id = $1", b);
    ExpectOnlyTheDamagedFail(*stubs.jobs, a, b, c);
  }
  // The database itself is intact (SQLite: quick_check passes): the server restarts on it.
  server->Signal(SIGTERM);
  ASSERT_EQ(server->Wait(), 0);
  server = std::make_unique<ChildServer>(std::vector<std::string>{"--db", db});
  ASSERT_GT(server->port(), 0);
  Stubs stubs(Connect(server->port()));
  ExpectOnlyTheDamagedFail(*stubs.jobs, a, b, c);
}

INSTANTIATE_TEST_SUITE_P(Stores, DamagedRowsTest,
                         ::testing::Values(StoreKind::kSqlite, StoreKind::kPostgres), StoreName);

}  // namespace
}  // namespace swingplate::testing
