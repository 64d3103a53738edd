// The PostgreSQL job store's own behaviour, against a real PostgreSQL server
// (postgres_cluster.h): what --db accepts and how a URI is shown (never its
// password), servers starting together migrate the schema once, a newer
// schema and a second server are refused, an unreachable database answers
// UNAVAILABLE with the job service NOT_SERVING while simulations go on, and
// the server reconnects when the database comes back (and resumes the jobs
// it could not). What every store does is tested over both stores: the jobs,
// retention and damaged-rows tests.
#include <gtest/gtest.h>
#include <signal.h>

#include <filesystem>
#include <fstream>
#include <thread>

#include "postgres_cluster.h"
#include "service/db_target.h"
#include "service/postgres_job_store.h"
#include "service_test_support.h"

namespace swingplate::testing {
namespace {

using service::DbTarget;
using service::ParseDbTarget;
using std::chrono::milliseconds;
using std::chrono::seconds;

constexpr int kServing = 1;
constexpr int kNotServing = 2;
constexpr const char* kJobService = "swingplate.v1.JobService";
constexpr const char* kSimulationService = "swingplate.v1.SimulationService";

TEST(DbTargetTest, PathsAndSqlitePrefixAreFilesUrisArePostgres) {
  Result<DbTarget> plain = ParseDbTarget("jobs.sqlite");
  ASSERT_TRUE(plain.ok());
  EXPECT_EQ(plain->kind, DbTarget::Kind::kSqlite);
  EXPECT_EQ(plain->location, "jobs.sqlite");
  Result<DbTarget> prefixed = ParseDbTarget("sqlite:/var/lib/x/jobs.db");
  ASSERT_TRUE(prefixed.ok());
  EXPECT_EQ(prefixed->kind, DbTarget::Kind::kSqlite);
  EXPECT_EQ(prefixed->location, "/var/lib/x/jobs.db");
  for (const char* uri : {"postgresql://u@db/jobs", "postgres://db:5433/jobs"}) {
    Result<DbTarget> pg = ParseDbTarget(uri);
    ASSERT_TRUE(pg.ok());
    EXPECT_EQ(pg->kind, DbTarget::Kind::kPostgres);
    EXPECT_EQ(pg->location, uri);
    EXPECT_EQ(pg->shown, uri);  // nothing secret in it
  }
  for (const char* empty : {"", "sqlite:"}) {
    Result<DbTarget> bad = ParseDbTarget(empty);
    ASSERT_FALSE(bad.ok());
    EXPECT_EQ(bad.status().code(), StatusCode::kInvalidArgument);
  }
}

TEST(DbTargetTest, PasswordsAreRedactedWhereverTheyAre) {
  EXPECT_EQ(service::RedactDbUri("postgresql://app:s3cret@db:5432/jobs"),
            "postgresql://app:***@db:5432/jobs");
  EXPECT_EQ(service::RedactDbUri("postgres://app:p%40ss@db/jobs?sslmode=require&password=two"),
            "postgres://app:***@db/jobs?sslmode=require&password=***");
  EXPECT_EQ(service::RedactDbUri("postgresql://db/jobs?password=x&user=app"),
            "postgresql://db/jobs?password=***&user=app");
  // An unencoded '@' in the password: all of it is masked, not just the part before.
  EXPECT_EQ(service::RedactDbUri("postgresql://app:a@b@db/jobs"), "postgresql://app:***@db/jobs");
  EXPECT_EQ(service::RedactDbUri("postgresql://app@db/jobs"), "postgresql://app@db/jobs");
  EXPECT_EQ(service::Scrub("failed for s3cret and s3cret", "s3cret"), "failed for *** and ***");
}

TEST(DbTargetTest, ASqlitePrefixedPathIsTheServersFile) {
  TempDir dir;
  ChildServer server({"--db", "sqlite:" + dir.File("prefixed.sqlite")});
  ASSERT_GT(server.port(), 0);
  EXPECT_TRUE(std::filesystem::exists(dir.File("prefixed.sqlite")));
}

class PostgresStoreTest : public ::testing::Test {
 protected:
  void SetUp() override {
    cluster_ = PostgresCluster::Shared();
    if (cluster_ == nullptr) GTEST_SKIP() << "no PostgreSQL (SWINGPLATE_SKIP_POSTGRES)";
    uri_ = cluster_->NewDatabase();
    ASSERT_FALSE(uri_.empty());
  }
  static service::PostgresJobStore::Options Shared(const std::string& uri) {
    service::PostgresJobStore::Options options;
    options.uri = uri;
    options.exclusive = false;
    return options;
  }
  PostgresCluster* cluster_ = nullptr;
  std::string uri_;
};

TEST_F(PostgresStoreTest, ServersStartingTogetherOnAnEmptyDatabaseMigrateOnce) {
  constexpr int kServers = 6;
  std::vector<std::thread> threads;
  std::vector<Status> opened(kServers);
  for (int i = 0; i < kServers; ++i) {
    threads.emplace_back(
        [&, i] { opened[i] = service::PostgresJobStore::Open(Shared(uri_)).status(); });
  }
  for (std::thread& t : threads) t.join();
  for (const Status& s : opened) EXPECT_TRUE(s.ok()) << s.message();
  EXPECT_EQ(PostgresCluster::Exec(uri_, "SELECT version FROM swingplate_schema"),
            service::PostgresJobStore::SchemaVersion());
  // Opened again: already at the version, nothing to do.
  EXPECT_TRUE(service::PostgresJobStore::Open(Shared(uri_)).ok());
}

// A point stored twice keeps the first (its arrival answered again), and
// the next point's arrival follows without a gap: the failed second insert
// left the job's counter and bytes as they were.
TEST_F(PostgresStoreTest, APointStoredTwiceKeepsTheFirstWithoutAGap) {
  Result<std::unique_ptr<service::PostgresJobStore>> store =
      service::PostgresJobStore::Open(Shared(uri_));
  ASSERT_TRUE(store.ok()) << store.status().message();
  service::StoredJob job;
  job.job.set_job_id("job-twice");
  job.job.set_request_id("twice");
  ASSERT_TRUE((*store)->CreateJob(job).ok());
  v1::PointResult result;
  result.set_index(7);
  result.add_parameters()->set_value(1.5);
  EXPECT_EQ((*store)->AddResult(job.job, result).value(), 0u);
  const uint64_t bytes = (*store)->JobBytes("job-twice").value();
  result.mutable_parameters(0)->set_value(2.5);  // a different second result
  EXPECT_EQ((*store)->AddResult(job.job, result).value(), 0u);
  EXPECT_EQ((*store)->JobBytes("job-twice").value(), bytes);
  result.set_index(3);
  EXPECT_EQ((*store)->AddResult(job.job, result).value(), 1u);
  std::vector<service::StoredResult> stored =
      (*store)->ResultsByArrival("job-twice", 0, 10).value();
  ASSERT_EQ(stored.size(), 2u);
  EXPECT_EQ(stored[0].result.index(), 7u);
  EXPECT_EQ(stored[0].result.parameters(0).value(), 1.5);
  EXPECT_EQ(stored[1].arrival, 1u);
}

TEST_F(PostgresStoreTest, ADatabaseOfANewerSchemaIsRefused) {
  ASSERT_TRUE(service::PostgresJobStore::Open(Shared(uri_)).ok());
  ASSERT_EQ(PostgresCluster::Exec(uri_, "INSERT INTO swingplate_schema (version) VALUES (99)"), 1);
  Result<std::unique_ptr<service::PostgresJobStore>> newer =
      service::PostgresJobStore::Open(Shared(uri_));
  ASSERT_FALSE(newer.ok());
  EXPECT_EQ(newer.status().code(), StatusCode::kFailedPrecondition);
  EXPECT_NE(newer.status().message().find("schema version 99, newer than this server's"),
            std::string::npos)
      << newer.status().message();
  EXPECT_EQ(newer.status().message().find(cluster_->password()), std::string::npos);
}

TEST_F(PostgresStoreTest, ASecondServerIsRefusedAndNoLogShowsThePassword) {
  ChildServer first({"--db", uri_});
  ASSERT_GT(first.port(), 0);
  const ServerExit second = RunServerToExit({"--db", uri_});
  EXPECT_EQ(second.code, 1);
  EXPECT_NE(second.stderr_text.find("is in use by another swingplate-server"), std::string::npos)
      << second.stderr_text;
  EXPECT_NE(second.stderr_text.find("pid " + std::to_string(first.pid())), std::string::npos)
      << second.stderr_text;
  EXPECT_NE(second.stderr_text.find(service::RedactDbUri(uri_)), std::string::npos)
      << second.stderr_text;
  EXPECT_EQ(second.stderr_text.find(cluster_->password()), std::string::npos);

  // A server that runs, logs "listening" with the database, and is stopped.
  first.Signal(SIGTERM);
  ASSERT_EQ(first.Wait(), 0);
  const ServerExit logged = RunServerToExit({"--db", uri_}, seconds(2));
  EXPECT_NE(logged.stderr_text.find("listening"), std::string::npos) << logged.stderr_text;
  EXPECT_NE(logged.stderr_text.find("swingplate:***@"), std::string::npos) << logged.stderr_text;
  EXPECT_EQ(logged.stderr_text.find(cluster_->password()), std::string::npos);
}

TEST_F(PostgresStoreTest, APasswordFromAFileConnectsAndIsNotLogged) {
  TempDir dir;
  std::ofstream(dir.File("pw")) << cluster_->password() << "\n";
  const std::string database = uri_.substr(uri_.rfind('/') + 1);
  const ServerExit run = RunServerToExit(
      {"--db", cluster_->Uri(database, false), "--db-password-file", dir.File("pw")}, seconds(2));
  EXPECT_NE(run.stderr_text.find("job database migrated"), std::string::npos) << run.stderr_text;
  EXPECT_EQ(run.stderr_text.find("unreachable"), std::string::npos) << run.stderr_text;
  EXPECT_EQ(run.stderr_text.find(cluster_->password()), std::string::npos);
}

// Polls `probe` until it returns `want` (the monitor looks once a second).
template <typename Probe, typename T>
bool Eventually(Probe probe, T want) {
  const auto until = std::chrono::steady_clock::now() + seconds(30);
  while (probe() != want) {
    if (std::chrono::steady_clock::now() > until) return false;
    std::this_thread::sleep_for(milliseconds(50));
  }
  return true;
}

grpc::Status GetJob(v1::JobService::Stub& jobs, const std::string& job_id, v1::Job* job) {
  v1::GetJobRequest request;
  request.set_job_id(job_id);
  grpc::ClientContext context;
  return jobs.GetJob(&context, request, job);
}

v1::SubmitJobRequest QuickJob(const std::string& request_id) {
  v1::SubmitJobRequest request;
  request.set_request_id(request_id);
  *request.mutable_sweep() = LinearSweep(ScenarioMessage(0.01), "stiffness", 1e8, 6e8, 3);
  return request;
}

void ExpectUnreachable(const grpc::Status& s, const std::string& secret) {
  EXPECT_EQ(s.error_code(), grpc::StatusCode::UNAVAILABLE) << s.error_message();
  EXPECT_NE(s.error_message().find("is unreachable"), std::string::npos) << s.error_message();
  EXPECT_NE(s.error_message().find("postgresql://swingplate:***@"), std::string::npos)
      << s.error_message();
  EXPECT_EQ(s.error_message().find(secret), std::string::npos) << s.error_message();
}

TEST_F(PostgresStoreTest, AnUnreachableDatabaseAnswersUnavailableAndSimulationsGoOn) {
  const std::string secret = "hunter2-" + cluster_->password();
  service::ServerOptions options = InProcessServer::Options();
  options.db_path =
      "postgresql://swingplate:" + secret + "@%2Ftmp%2Fswingplate-no-such-socket-dir:5432/jobs";
  InProcessServer server(options);
  v1::Job job;
  grpc::ClientContext submit;
  ExpectUnreachable(server.jobs().SubmitJob(&submit, QuickJob("q"), &job), secret);
  ExpectUnreachable(GetJob(server.jobs(), "job-x", &job), secret);
  auto channel = server.stubs().channel;
  EXPECT_TRUE(Eventually([&] { return HealthStatusOf(channel, kJobService); }, kNotServing));
  EXPECT_EQ(HealthStatusOf(channel, kSimulationService), kServing);
  v1::ModelInfo info;
  grpc::ClientContext context;
  ASSERT_TRUE(server.sim().GetModelInfo(&context, v1::GetModelInfoRequest(), &info).ok());
  EXPECT_EQ(info.SerializeAsString().find(secret), std::string::npos);
}

TEST_F(PostgresStoreTest, AWrongPasswordIsUnavailableWithTheReasonNotThePassword) {
  const std::string wrong = "wrong-" + cluster_->password();
  std::string uri = uri_;
  uri.replace(uri.find(cluster_->password()), cluster_->password().size(), wrong);
  service::ServerOptions options = InProcessServer::Options();
  options.db_path = uri;
  InProcessServer server(options);
  v1::Job job;
  const grpc::Status s = GetJob(server.jobs(), "job-x", &job);
  ExpectUnreachable(s, wrong);
  EXPECT_NE(s.error_message().find("password authentication failed"), std::string::npos)
      << s.error_message();
}

TEST_F(PostgresStoreTest, TheServerReconnectsWhenTheDatabaseComesBack) {
  service::ServerOptions options = InProcessServer::Options();
  options.db_path = uri_;
  InProcessServer server(options);
  v1::Job job;
  grpc::ClientContext submit;
  ASSERT_TRUE(server.jobs().SubmitJob(&submit, QuickJob("before"), &job).ok());
  job = PollUntilJobEnds(server.jobs(), job, seconds(30));
  ASSERT_EQ(job.state(), v1::JOB_STATE_SUCCEEDED);

  ASSERT_TRUE(cluster_->Stop());
  v1::Job read;
  ExpectUnreachable(GetJob(server.jobs(), job.job_id(), &read), cluster_->password());
  auto channel = server.stubs().channel;
  EXPECT_TRUE(Eventually([&] { return HealthStatusOf(channel, kJobService); }, kNotServing));

  ASSERT_TRUE(cluster_->Start());
  // No call needed: the monitor's probe reconnects, the health follows.
  EXPECT_TRUE(Eventually([&] { return HealthStatusOf(channel, kJobService); }, kServing));
  const grpc::Status back = GetJob(server.jobs(), job.job_id(), &read);
  ASSERT_TRUE(back.ok()) << back.error_message();
  EXPECT_EQ(read.state(), v1::JOB_STATE_SUCCEEDED);
  grpc::ClientContext again;
  v1::Job after;
  ASSERT_TRUE(server.jobs().SubmitJob(&again, QuickJob("after"), &after).ok());
  after = PollUntilJobEnds(server.jobs(), after, seconds(30));
  EXPECT_EQ(after.state(), v1::JOB_STATE_SUCCEEDED);
}

// A job point of about 20 ms (20,000 steps): a job of such points is still
// running when the test stops its database or its server (50-step points
// all finished within one poll on a quiet machine).
v1::Scenario SlowPoint() {
  v1::Scenario slow = ScenarioMessage(2);
  slow.mutable_model()->set_friction_radius_m(0);
  slow.mutable_solver()->set_step_s(1e-4);
  return slow;
}

// The database stopped (as a crash) while a job runs and started again a
// second later: the job pauses (its points cannot be stored), resumes when
// the database answers and ends with every point exactly once.
TEST_F(PostgresStoreTest, TheDatabaseRestartingMidJobLosesAndDuplicatesNoPoint) {
  service::ServerOptions options = InProcessServer::Options();
  options.db_path = uri_;
  InProcessServer server(options);
  constexpr uint32_t kPoints = 60;
  v1::SubmitJobRequest request;
  request.set_request_id("restart");
  *request.mutable_sweep() = LinearSweep(SlowPoint(), "stiffness", 1e8, 6e8, kPoints);
  v1::Job job;
  grpc::ClientContext submit;
  ASSERT_TRUE(server.jobs().SubmitJob(&submit, request, &job).ok());
  v1::Job before;
  ASSERT_TRUE(Eventually(
      [&] {
        return GetJob(server.jobs(), job.job_id(), &before).ok() && before.progress().done() >= 5;
      },
      true));
  ASSERT_TRUE(cluster_->Stop());
  ASSERT_LT(before.progress().done(), kPoints) << "the job ended before the database stopped";
  std::this_thread::sleep_for(seconds(1));
  ASSERT_TRUE(cluster_->Start());
  ASSERT_TRUE(Eventually([&] { return GetJob(server.jobs(), job.job_id(), &job).ok(); }, true));
  job = PollUntilJobEnds(server.jobs(), job, seconds(60));
  ASSERT_EQ(job.state(), v1::JOB_STATE_SUCCEEDED) << job.error();
  EXPECT_EQ(job.progress().done(), kPoints);
  v1::GetJobResultsRequest fetch;
  fetch.set_job_id(job.job_id());
  fetch.set_page_size(1000);
  v1::GetJobResultsResponse page;
  grpc::ClientContext context;
  ASSERT_TRUE(server.jobs().GetJobResults(&context, fetch, &page).ok());
  ASSERT_EQ(page.results_size(), static_cast<int>(kPoints));
  for (uint32_t i = 0; i < kPoints; ++i) EXPECT_EQ(page.results(i).index(), i);
}

// A server that starts while the database is down serves simulations, and
// once the database is up resumes the unfinished job a previous server left.
TEST_F(PostgresStoreTest, AServerStartedWhileTheDatabaseIsDownResumesJobsWhenItIsUp) {
  service::ServerOptions options = InProcessServer::Options();
  options.db_path = uri_;
  v1::SubmitJobRequest request;
  request.set_request_id("left");
  *request.mutable_sweep() = LinearSweep(SlowPoint(), "stiffness", 1e8, 6e8, 100);
  v1::Job job;
  {
    InProcessServer first(options);
    grpc::ClientContext submit;
    ASSERT_TRUE(first.jobs().SubmitJob(&submit, request, &job).ok());
  }  // shut down: the job stays RUNNING in the database
  ASSERT_EQ(PostgresCluster::Exec(
                uri_, "SELECT 1 FROM jobs WHERE state = " + std::to_string(v1::JOB_STATE_RUNNING)),
            1)
      << "the job ended before its server did";
  ASSERT_TRUE(cluster_->Stop());
  InProcessServer second(options);
  auto channel = second.stubs().channel;
  EXPECT_EQ(HealthStatusOf(channel, kSimulationService), kServing);
  v1::Job read;
  ExpectUnreachable(GetJob(second.jobs(), job.job_id(), &read), cluster_->password());
  ASSERT_TRUE(cluster_->Start());
  ASSERT_TRUE(Eventually([&] { return GetJob(second.jobs(), job.job_id(), &read).ok(); }, true));
  read = PollUntilJobEnds(second.jobs(), read, seconds(60));
  EXPECT_EQ(read.state(), v1::JOB_STATE_SUCCEEDED) << read.error();
  EXPECT_EQ(read.progress().done(), 100u);
}

}  // namespace
}  // namespace swingplate::testing
