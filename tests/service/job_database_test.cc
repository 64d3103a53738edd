// The SQLite job database against real server processes: one server per
// file (a second one refuses to start and names the holder), and a damaged
// file is refused at start with what to do, instead of serving and failing
// jobs later with "database disk image is malformed".
#include <gtest/gtest.h>
#include <signal.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

#include "service/job_store.h"
#include "service_test_support.h"

namespace swingplate::testing {
namespace {

using std::chrono::milliseconds;
using std::chrono::seconds;

v1::Job SubmitAndWait(v1::JobService::Stub& jobs, const std::string& request_id, int points) {
  v1::SubmitJobRequest request;
  request.set_request_id(request_id);
  *request.mutable_sweep() = LinearSweep(ScenarioMessage(0.05), "stiffness", 1e8, 6e8, points);
  for (const std::string channel : {"t", "N2"})
    *request.mutable_history()->add_channels() = channel;
  v1::Job job;
  grpc::ClientContext context;
  EXPECT_TRUE(jobs.SubmitJob(&context, request, &job).ok());
  job = PollUntilJobEnds(jobs, job, seconds(30));
  EXPECT_EQ(job.state(), v1::JOB_STATE_SUCCEEDED);
  return job;
}

TEST(JobDatabaseTest, ASecondServerOnTheSameFileRefusesToStart) {
  TempDir dir;
  const std::string db = dir.File("jobs.sqlite");
  auto first = std::make_unique<ChildServer>(std::vector<std::string>{"--db", db});
  ASSERT_GT(first->port(), 0);

  const ServerExit second = RunServerToExit({"--db", db});
  EXPECT_EQ(second.code, 1);
  EXPECT_NE(second.stderr_text.find("job database " + db + " is in use by another"),
            std::string::npos)
      << second.stderr_text;
  EXPECT_NE(second.stderr_text.find("pid " + std::to_string(first->pid())), std::string::npos)
      << second.stderr_text;
  // The first server is unaffected.
  EXPECT_EQ(HealthStatus(Connect(first->port())), 1);

  // The kernel drops the lock with its holder, even on kill -9: no stale lock.
  first->Signal(SIGKILL);
  first->Wait();
  ChildServer after({"--db", db});
  EXPECT_GT(after.port(), 0);
}

TEST(JobDatabaseTest, ADamagedFileIsRefusedAtStartWithWhatToDo) {
  TempDir dir;
  const std::string db = dir.File("jobs.sqlite");
  {
    ChildServer server({"--db", db, "--threads", "2"});
    Stubs stubs(Connect(server.port()));
    for (int i = 0; i < 3; ++i) SubmitAndWait(*stubs.jobs, "fill-" + std::to_string(i), 40);
    server.Signal(SIGTERM);
    ASSERT_EQ(server.Wait(), 0);
  }
  // A clean shutdown leaves everything in the main file (no WAL to replay).
  EXPECT_TRUE(!std::filesystem::exists(db + "-wal") ||
              std::filesystem::file_size(db + "-wal") == 0);
  const uintmax_t size = std::filesystem::file_size(db);
  ASSERT_GT(size, 64u << 10) << "too small to damage in the middle";
  {
    // The server starts on the intact file.
    ChildServer intact({"--db", db});
    ASSERT_GT(intact.port(), 0);
    intact.Signal(SIGTERM);
    ASSERT_EQ(intact.Wait(), 0);
  }
  {
    std::fstream file(db, std::ios::in | std::ios::out | std::ios::binary);
    file.seekp(static_cast<std::streamoff>(size / 2));
    const std::string garbage(16 << 10, '\xde');
    file.write(garbage.data(), static_cast<std::streamsize>(garbage.size()));
  }
  const ServerExit damaged = RunServerToExit({"--db", db});
  EXPECT_EQ(damaged.code, 1);
  for (const std::string& part :
       {"job database " + db + " is damaged", std::string("PRAGMA quick_check"),
        std::string("move " + db), std::string(".recover")}) {
    EXPECT_NE(damaged.stderr_text.find(part), std::string::npos)
        << "missing \"" << part << "\" in: " << damaged.stderr_text;
  }
}

}  // namespace
}  // namespace swingplate::testing
