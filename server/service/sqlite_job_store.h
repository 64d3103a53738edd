// SqliteJobStore: the JobStore in one SQLite file (--db), in WAL mode with
// synchronous=NORMAL: every committed transaction survives a crash or kill -9
// of the server process (an OS crash or power loss may lose the last few).
// Jobs and results are stored as serialized protobuf messages next to the
// columns the queries need. Files from before jobs had owners are migrated
// when opened (their jobs keep owner "").
//
// One server per file: Open() takes an exclusive lock on "<path>.lock" for
// the store's life and refuses a file another server holds. It also runs
// PRAGMA quick_check and refuses a damaged file with what to do about it.
//
// Thread safety: one connection guarded by a mutex; every method may be called
// from any thread.
#pragma once

#include <initializer_list>
#include <memory>
#include <mutex>
#include <string>

#include "service/file_lock.h"
#include "service/job_store.h"
#include "sync/mutex.h"

struct sqlite3;

namespace swingplate::service {

class SqliteJobStore final : public JobStore {
 public:
  // Opens (creating if needed) the database file and its schema.
  static Result<std::unique_ptr<SqliteJobStore>> Open(const std::string& path);
  ~SqliteJobStore() override;

  Result<std::pair<StoredJob, bool>> CreateJob(const StoredJob& job) override;
  Result<std::optional<StoredJob>> GetJob(std::string_view job_id) override;
  Result<std::optional<StoredJob>> FindByRequestId(std::string_view owner,
                                                   std::string_view request_id) override;
  Status UpdateJob(const v1::Job& job) override;
  Result<uint64_t> AddResult(const v1::Job& job, const v1::PointResult& result) override;
  Result<std::vector<StoredResult>> ResultsByArrival(std::string_view job_id, uint64_t from,
                                                     size_t limit) override;
  Result<std::vector<v1::PointResult>> ResultsByIndex(std::string_view job_id, uint64_t start,
                                                      size_t limit, uint64_t max_bytes,
                                                      uint64_t* next) override;
  Result<std::vector<uint64_t>> StoredPointIndices(std::string_view job_id) override;
  Result<JobPage> ListJobs(v1::JobState state, size_t page_size, std::string_view page_token,
                           std::optional<std::string_view> owner) override;
  Result<std::vector<StoredJob>> UnfinishedJobs() override;
  Result<uint64_t> JobBytes(std::string_view job_id) override;
  Result<uint64_t> TotalBytes() override;

 private:
  SqliteJobStore(sqlite3* db, std::unique_ptr<FileLock> lock) : lock_(std::move(lock)), db_(db) {}
  // The first job matching `condition`, its ?s bound to `values` in order.
  Result<std::optional<StoredJob>> GetJobWhere(const char* condition,
                                               std::initializer_list<std::string_view> values);
  Result<uint64_t> SumBytes(const char* sql, std::string_view job_id);

  std::unique_ptr<FileLock> lock_;  // held for the store's life: one server per file
  Mutex mu_;
  sqlite3* db_ GUARDED_BY(mu_);  // the connection is used only with mu_ held
};

}  // namespace swingplate::service
