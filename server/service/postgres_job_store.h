// PostgresJobStore: the JobStore in a PostgreSQL database (--db
// postgresql://...), through libpq. Same rows as SqliteJobStore (job_store.h):
// serialized protobuf messages next to the columns the queries need; keys
// (job_id, owner, request_id) are bytea so that any bytes a client sends
// compare as bytes, as in SQLite. Each job row counts its next arrival index
// and its results' bytes, so AddResult numbers arrivals under the job row's
// lock and the quotas read one small table.
//
// Schema: a version table (swingplate_schema) and numbered migrations, run at
// Open() under a PostgreSQL advisory lock so that servers starting together
// do not collide; a database migrated by a newer server is refused.
//
// One server per database (for now): the job manager runs a job's points in
// the server that started it, so Open() takes a session advisory lock for the
// store's life and a second server is refused, as for a SQLite file.
//
// The connection: one, guarded by a mutex. A database that cannot be reached
// (at Open() or later) makes calls answer UNAVAILABLE naming the redacted URI;
// the next call after a backoff (0.1 s doubling to 5 s) connects again, takes
// the lock and migrates as at Open(). A statement on a connection that broke
// since its last use is retried once on a new one (every method is
// idempotent: a point stored twice keeps the first).
//
// Secrets: the password (in the URI, PGPASSFILE, or passed as `password`)
// never appears in a message: URIs are shown redacted (db_target.h) and
// libpq's messages are scrubbed of it.
//
// Thread safety: every method may be called from any thread.
#pragma once

#include <chrono>
#include <initializer_list>
#include <memory>
#include <string>

#include "service/job_store.h"
#include "sync/mutex.h"

struct pg_conn;
struct pg_result;

namespace swingplate::service {

class PostgresJobStore final : public JobStore {
 public:
  struct Options {
    std::string uri;        // libpq connection URI
    std::string password;   // if not empty: overrides the URI's (--db-password-file)
    bool exclusive = true;  // take the one-server-per-database lock
  };
  // Fails for a URI libpq cannot parse, a database another server holds and
  // a schema newer than this server's; an unreachable database is not an
  // error here (the store connects when it can, see above).
  static Result<std::unique_ptr<PostgresJobStore>> Open(Options options);
  ~PostgresJobStore() override;

  // The schema version this server writes.
  static int SchemaVersion();
  Status Ping() override;  // SELECT 1 (connecting if needed)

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
  Result<std::vector<FinishedJobInfo>> FinishedJobs() override;
  Result<bool> DeleteFinishedJob(std::string_view job_id) override;

  // A statement parameter: bytes (text and bytea, sent as binary) or an integer.
  struct Param {
    std::string_view bytes;
    std::string number;
    bool is_number = false;
  };
  class Rows;

 private:
  using Clock = std::chrono::steady_clock;
  PostgresJobStore(Options options, std::string shown, std::string secret);
  // Connects (unless connected), takes the lock and migrates; honours the backoff.
  Status Connect() REQUIRES(mu_);
  Status Setup() REQUIRES(mu_);  // the lock and the migrations on a new connection
  void Disconnect() REQUIRES(mu_);
  // True (once per call: `*attempts`) when the statement that just failed
  // lost the connection: the caller runs it again on a new one.
  bool RetryOnNewConnection(int* attempts) REQUIRES(mu_);
  Result<Rows> Query(const char* sql, std::initializer_list<Param> params) REQUIRES(mu_);
  // Query, retried once on a new connection.
  Result<Rows> Run(const char* sql, std::initializer_list<Param> params) REQUIRES(mu_);
  Status Exec(const char* sql) REQUIRES(mu_);
  Status Failure(const pg_result* result) REQUIRES(mu_);
  Status Migrate() REQUIRES(mu_);
  Status TakeServerLock() REQUIRES(mu_);
  Status Unreachable(const std::string& why) const;
  Result<std::optional<StoredJob>> GetJobWhere(const char* condition,
                                               std::initializer_list<Param> params);
  Result<uint64_t> AddResultOnce(const v1::Job& job, const v1::PointResult& result) REQUIRES(mu_);

  const Options options_;
  const std::string shown_;   // the redacted URI
  const std::string secret_;  // the password in effect (scrubbed from messages)

  mutable Mutex mu_;
  pg_conn* conn_ GUARDED_BY(mu_) = nullptr;
  bool broken_ GUARDED_BY(mu_) = false;  // the last statement lost the connection
  Status last_error_ GUARDED_BY(mu_);
  std::string last_sqlstate_ GUARDED_BY(mu_);  // of the last failed statement
  Clock::time_point next_attempt_ GUARDED_BY(mu_){};
  Clock::duration backoff_ GUARDED_BY(mu_){};
};

}  // namespace swingplate::service
