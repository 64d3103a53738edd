#include "service/sqlite_job_store.h"

#include <sqlite3.h>

#include <string>
#include <utility>
#include <vector>

#include "service/call_log.h"
#include "service/job_rows.h"

namespace swingplate::service {
namespace {

// The jobs table (under `name`: the owner migration builds it beside the
// old one). owner: the principal that submitted the job (authenticator.h),
// "" for jobs stored before ownership existed or without authentication;
// request_id is unique per owner (idempotency per principal).
std::string JobsTable(const char* name) {
  return std::string("CREATE TABLE IF NOT EXISTS ") + name + R"sql( (
  seq        INTEGER PRIMARY KEY AUTOINCREMENT,
  job_id     TEXT NOT NULL UNIQUE,
  owner      TEXT NOT NULL DEFAULT '',
  request_id TEXT NOT NULL,
  state      INTEGER NOT NULL,
  job        BLOB NOT NULL,      -- swingplate.v1.Job
  request    BLOB NOT NULL,      -- swingplate.v1.SubmitJobRequest
  UNIQUE (owner, request_id)
);)sql";
}

constexpr const char* kSchema = R"sql(
CREATE TABLE IF NOT EXISTS results (
  job_id      TEXT NOT NULL,
  point_index INTEGER NOT NULL,
  arrival     INTEGER NOT NULL,
  result      BLOB NOT NULL,     -- swingplate.v1.PointResult
  PRIMARY KEY (job_id, point_index)
);
CREATE UNIQUE INDEX IF NOT EXISTS results_by_arrival ON results (job_id, arrival);
)sql";

// A prepared statement, finalized on scope exit.
class Statement {
 public:
  Statement(sqlite3* db, const char* sql) : db_(db) {
    rc_ = sqlite3_prepare_v2(db, sql, -1, &stmt_, nullptr);
  }
  ~Statement() { sqlite3_finalize(stmt_); }
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;

  bool ok() const { return rc_ == SQLITE_OK || rc_ == SQLITE_ROW || rc_ == SQLITE_DONE; }
  // A page SQLite finds damaged (SQLITE_CORRUPT) is lost data, as a record
  // that does not parse; anything else is the server's problem.
  Status error() const {
    const std::string message = std::string("job database: ") + sqlite3_errmsg(db_);
    return (rc_ & 0xff) == SQLITE_CORRUPT ? Status::DataLoss(message) : Status::Internal(message);
  }

  Statement& Bind(int i, std::string_view text) {
    if (ok())
      rc_ =
          sqlite3_bind_text(stmt_, i, text.data(), static_cast<int>(text.size()), SQLITE_TRANSIENT);
    return *this;
  }
  Statement& Bind(int i, int64_t value) {
    if (ok()) rc_ = sqlite3_bind_int64(stmt_, i, value);
    return *this;
  }
  Statement& BindBlob(int i, const std::string& bytes) {
    if (ok()) {
      rc_ = sqlite3_bind_blob(stmt_, i, bytes.data(), static_cast<int>(bytes.size()),
                              SQLITE_TRANSIENT);
    }
    return *this;
  }
  // True while a row is available; check ok() after the loop.
  bool Step() {
    if (!ok()) return false;
    rc_ = sqlite3_step(stmt_);
    return rc_ == SQLITE_ROW;
  }
  int64_t Int(int col) const { return sqlite3_column_int64(stmt_, col); }
  std::string Text(int col) const {
    const unsigned char* p = sqlite3_column_text(stmt_, col);
    return p == nullptr ? std::string() : std::string(reinterpret_cast<const char*>(p));
  }
  sqlite3_stmt* raw() const { return stmt_; }
  std::string Blob(int col) const {
    const void* p = sqlite3_column_blob(stmt_, col);
    return p == nullptr ? std::string()
                        : std::string(static_cast<const char*>(p),
                                      static_cast<size_t>(sqlite3_column_bytes(stmt_, col)));
  }

 private:
  sqlite3* db_;
  sqlite3_stmt* stmt_ = nullptr;
  int rc_;
};

Status Exec(sqlite3* db, const char* sql) {
  char* err = nullptr;
  if (sqlite3_exec(db, sql, nullptr, nullptr, &err) != SQLITE_OK) {
    std::string message = std::string("job database: ") + (err ? err : "error");
    sqlite3_free(err);
    return Status::Internal(message);
  }
  return Status::Ok();
}

// BEGIN IMMEDIATE ... COMMIT, rolled back unless Commit() succeeded.
class Transaction {
 public:
  explicit Transaction(sqlite3* db) : db_(db) { status_ = Exec(db, "BEGIN IMMEDIATE"); }
  ~Transaction() {
    if (status_.ok() && !committed_) (void)Exec(db_, "ROLLBACK");
  }
  const Status& status() const { return status_; }
  Status Commit() {
    Status s = Exec(db_, "COMMIT");
    committed_ = s.ok();
    return s;
  }

 private:
  sqlite3* db_;
  Status status_;
  bool committed_ = false;
};

// Rows of (job_id, job, request, owner) from column `first` on.
Result<StoredJob> ParseJob(const Statement& row, int first) {
  return ParseStoredJob(row.Text(first), row.Blob(first + 1), row.Blob(first + 2),
                        row.Text(first + 3));
}

// PRAGMA quick_check: "ok", or the first problem found (an error of the
// pragma itself, e.g. "database disk image is malformed", counts as one).
std::string QuickCheck(sqlite3* db) {
  Statement q(db, "PRAGMA quick_check(5)");
  std::vector<std::string> problems;
  while (q.Step()) {
    const unsigned char* text = sqlite3_column_text(q.raw(), 0);
    const std::string line = text ? reinterpret_cast<const char*>(text) : "";
    if (line != "ok") problems.push_back(line);
  }
  if (!q.ok()) problems.push_back(sqlite3_errmsg(db));
  if (problems.empty()) return "ok";
  std::string out = problems.front();
  if (problems.size() > 1) out += " (and " + std::to_string(problems.size() - 1) + " more)";
  return out;
}

Status Damaged(const std::string& path, const std::string& problem) {
  return Status::FailedPrecondition(
      "job database " + path + " is damaged (PRAGMA quick_check: " + problem +
      "); the server does not start on a damaged file. Stop every server that uses it, move " +
      path + " (with its -wal and -shm files) aside and start again: a new empty database is " +
      "created. What is still readable can be salvaged with `sqlite3 " + path +
      " .recover | sqlite3 NEW.sqlite`.");
}

bool HasColumn(sqlite3* db, const char* table, std::string_view column) {
  Statement q(db, (std::string("PRAGMA table_info(") + table + ")").c_str());
  while (q.Step()) {
    const unsigned char* name = sqlite3_column_text(q.raw(), 1);
    if (name != nullptr && column == reinterpret_cast<const char*>(name)) return true;
  }
  return false;
}

// Files written before jobs had owners: their jobs table lacks the owner
// column and has request_id unique on its own. SQLite cannot change a
// constraint in place, so the table is rebuilt (in one transaction, seq and
// every row kept, owner ""): such jobs are visible to admins and in
// unauthenticated mode, as before.
Status MigrateOwnerColumn(sqlite3* db) {
  if (HasColumn(db, "jobs", "owner")) return Status::Ok();
  Transaction tx(db);
  if (!tx.status().ok()) return tx.status();
  for (const std::string& sql :
       {JobsTable("jobs_owned"),
        std::string("INSERT INTO jobs_owned (seq, job_id, owner, request_id, state, job, request) "
                    "SELECT seq, job_id, '', request_id, state, job, request FROM jobs"),
        std::string("DROP TABLE jobs"), std::string("ALTER TABLE jobs_owned RENAME TO jobs")}) {
    if (Status s = Exec(db, sql.c_str()); !s.ok()) return s;
  }
  return tx.Commit();
}

}  // namespace

Result<std::unique_ptr<SqliteJobStore>> SqliteJobStore::Open(const std::string& path) {
  // One server per file: two would run the same jobs and both write their
  // results. The lock is taken before the file is touched.
  Result<std::unique_ptr<FileLock>> lock = FileLock::Acquire(path + ".lock");
  if (!lock.ok()) {
    return Status::FailedPrecondition(
        "job database " + path +
        " is in use by another swingplate-server: " + lock.status().message() +
        ". Give each server its own --db file, or let servers share jobs through a PostgreSQL " +
        "database (--db postgresql://...).");
  }
  sqlite3* db = nullptr;
  if (sqlite3_open_v2(path.c_str(), &db, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE, nullptr) !=
      SQLITE_OK) {
    std::string message =
        "cannot open job database " + path + ": " + (db ? sqlite3_errmsg(db) : "out of memory");
    sqlite3_close(db);
    return Status::FailedPrecondition(message);
  }
  std::unique_ptr<SqliteJobStore> store(new SqliteJobStore(db, std::move(lock).value()));
  sqlite3_busy_timeout(db, 5000);
  if (const std::string check = QuickCheck(db); check != "ok") return Damaged(path, check);
  bool old_jobs_table = false;
  {
    Statement q(db, "SELECT 1 FROM sqlite_master WHERE type = 'table' AND name = 'jobs'");
    old_jobs_table = q.Step();
  }
  const std::string jobs_table = JobsTable("jobs");
  for (const char* sql :
       {"PRAGMA journal_mode=WAL", "PRAGMA synchronous=NORMAL", jobs_table.c_str(), kSchema}) {
    if (Status s = Exec(db, sql); !s.ok()) {
      return Status::FailedPrecondition("job database " + path + ": " + s.message());
    }
  }
  if (old_jobs_table) {
    if (Status s = MigrateOwnerColumn(db); !s.ok()) {
      return Status::FailedPrecondition("job database " + path +
                                        ": adding the owner column: " + s.message());
    }
  }
  return store;
}

SqliteJobStore::~SqliteJobStore() { sqlite3_close(db_); }

Result<std::pair<StoredJob, bool>> SqliteJobStore::CreateJob(const StoredJob& job) {
  MutexLock lock(&mu_);
  Transaction tx(db_);
  if (!tx.status().ok()) return tx.status();
  {
    Statement find(
        db_, "SELECT job_id, job, request, owner FROM jobs WHERE owner = ? AND request_id = ?");
    find.Bind(1, job.owner).Bind(2, job.job.request_id());
    if (find.Step()) {
      Result<StoredJob> existing = ParseJob(find, 0);
      if (!existing.ok()) return existing.status();
      return std::make_pair(std::move(existing).value(), false);
    }
    if (!find.ok()) return find.error();
  }
  Statement insert(db_,
                   "INSERT INTO jobs (job_id, request_id, state, job, request, owner) VALUES (?, "
                   "?, ?, ?, ?, ?)");
  insert.Bind(1, job.job.job_id())
      .Bind(2, job.job.request_id())
      .Bind(3, static_cast<int64_t>(job.job.state()))
      .BindBlob(4, job.job.SerializeAsString())
      .BindBlob(5, job.request.SerializeAsString())
      .Bind(6, job.owner);
  insert.Step();
  if (!insert.ok()) return insert.error();
  if (Status s = tx.Commit(); !s.ok()) return s;
  return std::make_pair(job, true);
}

Result<std::optional<StoredJob>> SqliteJobStore::GetJobWhere(
    const char* condition, std::initializer_list<std::string_view> values) {
  MutexLock lock(&mu_);
  const std::string sql =
      std::string("SELECT job_id, job, request, owner FROM jobs WHERE ") + condition;
  Statement q(db_, sql.c_str());
  int i = 0;
  for (std::string_view value : values) q.Bind(++i, value);
  if (q.Step()) {
    Result<StoredJob> job = ParseJob(q, 0);
    if (!job.ok()) return job.status();
    return std::optional<StoredJob>(std::move(job).value());
  }
  if (!q.ok()) return q.error();
  return std::optional<StoredJob>();
}

Result<std::optional<StoredJob>> SqliteJobStore::GetJob(std::string_view job_id) {
  return GetJobWhere("job_id = ?", {job_id});
}

Result<std::optional<StoredJob>> SqliteJobStore::FindByRequestId(std::string_view owner,
                                                                 std::string_view request_id) {
  return GetJobWhere("owner = ? AND request_id = ?", {owner, request_id});
}

Status SqliteJobStore::UpdateJob(const v1::Job& job) {
  MutexLock lock(&mu_);
  Statement q(db_, "UPDATE jobs SET state = ?, job = ? WHERE job_id = ?");
  q.Bind(1, static_cast<int64_t>(job.state()))
      .BindBlob(2, job.SerializeAsString())
      .Bind(3, job.job_id());
  q.Step();
  return q.ok() ? Status::Ok() : q.error();
}

Result<uint64_t> SqliteJobStore::AddResult(const v1::Job& job, const v1::PointResult& result) {
  MutexLock lock(&mu_);
  Transaction tx(db_);
  if (!tx.status().ok()) return tx.status();
  {
    Statement existing(db_, "SELECT arrival FROM results WHERE job_id = ? AND point_index = ?");
    existing.Bind(1, job.job_id()).Bind(2, static_cast<int64_t>(result.index()));
    if (existing.Step()) return static_cast<uint64_t>(existing.Int(0));
    if (!existing.ok()) return existing.error();
  }
  int64_t arrival = 0;
  {
    Statement next(db_, "SELECT COALESCE(MAX(arrival) + 1, 0) FROM results WHERE job_id = ?");
    next.Bind(1, job.job_id());
    if (next.Step()) arrival = next.Int(0);
    if (!next.ok()) return next.error();
  }
  {
    Statement insert(
        db_, "INSERT INTO results (job_id, point_index, arrival, result) VALUES (?, ?, ?, ?)");
    insert.Bind(1, job.job_id())
        .Bind(2, static_cast<int64_t>(result.index()))
        .Bind(3, arrival)
        .BindBlob(4, result.SerializeAsString());
    insert.Step();
    if (!insert.ok()) return insert.error();
  }
  {
    Statement update(db_, "UPDATE jobs SET state = ?, job = ? WHERE job_id = ?");
    update.Bind(1, static_cast<int64_t>(job.state()))
        .BindBlob(2, job.SerializeAsString())
        .Bind(3, job.job_id());
    update.Step();
    if (!update.ok()) return update.error();
  }
  if (Status s = tx.Commit(); !s.ok()) return s;
  return static_cast<uint64_t>(arrival);
}

Result<std::vector<StoredResult>> SqliteJobStore::ResultsByArrival(std::string_view job_id,
                                                                   uint64_t from, size_t limit) {
  MutexLock lock(&mu_);
  Statement q(db_,
              "SELECT arrival, result, point_index FROM results WHERE job_id = ? AND arrival >= ? "
              "ORDER BY arrival LIMIT ?");
  q.Bind(1, job_id).Bind(2, static_cast<int64_t>(from)).Bind(3, static_cast<int64_t>(limit));
  std::vector<StoredResult> out;
  while (q.Step()) {
    StoredResult r;
    r.arrival = static_cast<uint64_t>(q.Int(0));
    if (!r.result.ParseFromString(q.Blob(1))) return DamagedResult(job_id, q.Int(2));
    out.push_back(std::move(r));
  }
  if (!q.ok()) return q.error();
  return out;
}

Result<std::vector<v1::PointResult>> SqliteJobStore::ResultsByIndex(std::string_view job_id,
                                                                    uint64_t start, size_t limit,
                                                                    uint64_t max_bytes,
                                                                    uint64_t* next) {
  MutexLock lock(&mu_);
  // One row more than asked tells whether anything follows.
  Statement q(db_,
              "SELECT point_index, result FROM results WHERE job_id = ? AND point_index >= ? "
              "ORDER BY point_index LIMIT ?");
  q.Bind(1, job_id).Bind(2, static_cast<int64_t>(start)).Bind(3, static_cast<int64_t>(limit) + 1);
  std::vector<v1::PointResult> out;
  uint64_t bytes = 0;
  *next = 0;
  while (q.Step()) {
    const std::string blob = q.Blob(1);
    if (out.size() == limit || (!out.empty() && bytes + blob.size() > max_bytes)) {
      *next = static_cast<uint64_t>(q.Int(0));
      break;
    }
    v1::PointResult r;
    if (!r.ParseFromString(blob)) return DamagedResult(job_id, q.Int(0));
    bytes += blob.size();
    out.push_back(std::move(r));
  }
  if (!q.ok()) return q.error();
  return out;
}

Result<std::vector<uint64_t>> SqliteJobStore::StoredPointIndices(std::string_view job_id) {
  MutexLock lock(&mu_);
  Statement q(db_, "SELECT point_index FROM results WHERE job_id = ? ORDER BY point_index");
  q.Bind(1, job_id);
  std::vector<uint64_t> out;
  while (q.Step()) out.push_back(static_cast<uint64_t>(q.Int(0)));
  if (!q.ok()) return q.error();
  return out;
}

Result<JobPage> SqliteJobStore::ListJobs(v1::JobState state, size_t page_size,
                                         std::string_view page_token,
                                         std::optional<std::string_view> owner) {
  Result<int64_t> token = ParsePageToken(page_token);
  if (!token.ok()) return token.status();
  const int64_t after = *token;
  MutexLock lock(&mu_);
  Statement q(db_,
              "SELECT seq, job_id, job, request, owner, request_id, state FROM jobs "
              "WHERE seq > ? AND (? = 0 OR state = ?) AND (? = 0 OR owner = ?) "
              "ORDER BY seq LIMIT ?");
  q.Bind(1, after)
      .Bind(2, static_cast<int64_t>(state))
      .Bind(3, static_cast<int64_t>(state))
      .Bind(4, int64_t{owner.has_value()})
      .Bind(5, owner.value_or(""))
      .Bind(6, static_cast<int64_t>(page_size) + 1);
  JobPage page;
  int64_t last = after;
  while (q.Step()) {
    if (page.jobs.size() == page_size) {
      page.next_page_token = std::to_string(last);
      break;
    }
    Result<StoredJob> job = ParseJob(q, 1);
    if (job.ok()) {
      page.jobs.push_back(std::move(job->job));
    } else {
      page.jobs.push_back(ListedFromColumns(q.Text(1), q.Text(5), q.Int(6), job.status()));
    }
    last = q.Int(0);
  }
  if (!q.ok()) return q.error();
  return page;
}

Result<std::vector<StoredJob>> SqliteJobStore::UnfinishedJobs() {
  MutexLock lock(&mu_);
  Statement q(db_,
              "SELECT job_id, job, request, owner FROM jobs WHERE state IN (?, ?) ORDER BY seq");
  q.Bind(1, static_cast<int64_t>(v1::JOB_STATE_QUEUED))
      .Bind(2, static_cast<int64_t>(v1::JOB_STATE_RUNNING));
  std::vector<StoredJob> out;
  while (q.Step()) {
    Result<StoredJob> job = ParseJob(q, 0);
    if (!job.ok()) {  // not resumed; GetJob answers DATA_LOSS for it, the others resume
      Log(LogLevel::kError, "job not resumed", {{"error", job.status().message()}});
      continue;
    }
    if (!IsTerminal(job->job.state())) out.push_back(std::move(job).value());
  }
  if (!q.ok()) return q.error();
  return out;
}

Result<uint64_t> SqliteJobStore::SumBytes(const char* sql, std::string_view job_id) {
  MutexLock lock(&mu_);
  Statement q(db_, sql);
  if (!job_id.empty()) q.Bind(1, job_id).Bind(2, job_id);
  uint64_t bytes = 0;
  // length() of a blob reads its size from the record header, not the blob.
  if (q.Step()) bytes = static_cast<uint64_t>(q.Int(0));
  if (!q.ok()) return q.error();
  return bytes;
}

Result<uint64_t> SqliteJobStore::JobBytes(std::string_view job_id) {
  return SumBytes(
      "SELECT COALESCE((SELECT SUM(length(job) + length(request)) FROM jobs WHERE job_id = ?), 0)"
      " + COALESCE((SELECT SUM(length(result)) FROM results WHERE job_id = ?), 0)",
      job_id);
}

Result<uint64_t> SqliteJobStore::TotalBytes() {
  return SumBytes(
      "SELECT COALESCE((SELECT SUM(length(job) + length(request)) FROM jobs), 0)"
      " + COALESCE((SELECT SUM(length(result)) FROM results), 0)",
      "");
}

Result<std::vector<FinishedJobInfo>> SqliteJobStore::FinishedJobs() {
  MutexLock lock(&mu_);
  Statement q(db_,
              "SELECT job_id, job, length(job) + length(request) + COALESCE((SELECT "
              "SUM(length(result)) FROM results WHERE results.job_id = jobs.job_id), 0) "
              "FROM jobs WHERE state IN (?, ?, ?)");
  q.Bind(1, static_cast<int64_t>(v1::JOB_STATE_SUCCEEDED))
      .Bind(2, static_cast<int64_t>(v1::JOB_STATE_FAILED))
      .Bind(3, static_cast<int64_t>(v1::JOB_STATE_CANCELLED));
  std::vector<FinishedJobInfo> out;
  while (q.Step()) {
    v1::Job job;
    if (!job.ParseFromString(q.Blob(1))) continue;  // a damaged record is kept for inspection
    out.push_back({job.job_id(), job.finished_unix_s(), static_cast<uint64_t>(q.Int(2))});
  }
  if (!q.ok()) return q.error();
  SortByFinish(&out);
  return out;
}

Result<bool> SqliteJobStore::DeleteFinishedJob(std::string_view job_id) {
  MutexLock lock(&mu_);
  Transaction tx(db_);
  if (!tx.status().ok()) return tx.status();
  Statement job(db_, "DELETE FROM jobs WHERE job_id = ? AND state IN (?, ?, ?)");
  job.Bind(1, job_id)
      .Bind(2, static_cast<int64_t>(v1::JOB_STATE_SUCCEEDED))
      .Bind(3, static_cast<int64_t>(v1::JOB_STATE_FAILED))
      .Bind(4, static_cast<int64_t>(v1::JOB_STATE_CANCELLED));
  job.Step();
  if (!job.ok()) return job.error();
  if (sqlite3_changes(db_) == 0) return false;
  Statement results(db_, "DELETE FROM results WHERE job_id = ?");
  results.Bind(1, job_id);
  results.Step();
  if (!results.ok()) return results.error();
  if (Status s = tx.Commit(); !s.ok()) return s;
  return true;
}

}  // namespace swingplate::service
