#include "service/postgres_job_store.h"

#include <endian.h>
#include <libpq-fe.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <string>
#include <utility>
#include <vector>

#include "service/call_log.h"
#include "service/db_target.h"
#include "service/job_rows.h"

namespace swingplate::service {
namespace {

using Param = PostgresJobStore::Param;

Param Bytes(std::string_view bytes) { return Param{bytes, {}, false}; }
Param Int(int64_t value) { return Param{{}, std::to_string(value), true}; }
Param State(v1::JobState state) { return Int(static_cast<int64_t>(state)); }

// Advisory lock keys (the two-int4 form): one space for swingplate, one key
// for the migrations, one for "a server uses this database".
constexpr int kLockSpace = 0x5357;  // "SW"
constexpr int kMigrationLock = 1;
constexpr int kServerLock = 2;

struct Migration {
  int version;
  const char* sql;
};

// Append only: a migration, once released, is never edited.
// results.job_id references its job, so deleting a job deletes its results.
constexpr Migration kMigrations[] = {
    {1, R"sql(
CREATE TABLE jobs (
  seq          BIGSERIAL PRIMARY KEY,
  job_id       BYTEA NOT NULL UNIQUE,
  owner        BYTEA NOT NULL,
  request_id   BYTEA NOT NULL,
  state        INTEGER NOT NULL,
  job          BYTEA NOT NULL,             -- swingplate.v1.Job
  request      BYTEA NOT NULL,             -- swingplate.v1.SubmitJobRequest
  next_arrival BIGINT NOT NULL DEFAULT 0,  -- the arrival index of its next result
  result_bytes BIGINT NOT NULL DEFAULT 0,  -- bytes of its stored results
  UNIQUE (owner, request_id)
);
CREATE INDEX jobs_by_state ON jobs (state, seq);
CREATE TABLE results (
  job_id      BYTEA NOT NULL REFERENCES jobs (job_id) ON DELETE CASCADE,
  point_index BIGINT NOT NULL,
  arrival     BIGINT NOT NULL,
  result      BYTEA NOT NULL,              -- swingplate.v1.PointResult
  PRIMARY KEY (job_id, point_index),
  UNIQUE (job_id, arrival)
);
)sql"},
};

constexpr int kLatestVersion = kMigrations[std::size(kMigrations) - 1].version;

constexpr std::chrono::milliseconds kFirstBackoff{100};
constexpr std::chrono::seconds kMaxBackoff{5};

// The password libpq would use from the URI (for scrubbing), "" if none.
Result<std::string> UriPassword(const std::string& uri) {
  char* error = nullptr;
  PQconninfoOption* options = PQconninfoParse(uri.c_str(), &error);
  if (options == nullptr) {
    std::string why = error != nullptr ? error : "out of memory";
    PQfreemem(error);
    while (!why.empty() && why.back() == '\n') why.pop_back();
    return Status::InvalidArgument("db", "is not a libpq connection URI (" + why + ")");
  }
  std::string password;
  for (const PQconninfoOption* o = options; o->keyword != nullptr; ++o) {
    if (std::strcmp(o->keyword, "password") == 0 && o->val != nullptr) password = o->val;
  }
  PQconninfoFree(options);
  return password;
}

std::string Trimmed(const char* message) {
  std::string out = message != nullptr ? message : "";
  while (!out.empty() && (out.back() == '\n' || out.back() == ' ')) out.pop_back();
  return out;
}

// "swingplate-server HOST pid N": what pg_stat_activity shows for a server's
// connection, and what a refused second server names.
std::string ApplicationName() {
  char host[64] = {};
  gethostname(host, sizeof host - 1);
  return "swingplate-server " + std::string(host) + " pid " + std::to_string(getpid());
}

}  // namespace

class PostgresJobStore::Rows {
 public:
  explicit Rows(PGresult* result) : result_(result) {}
  Rows(Rows&& other) noexcept : result_(std::exchange(other.result_, nullptr)) {}
  Rows& operator=(Rows&& other) noexcept {
    std::swap(result_, other.result_);
    return *this;
  }
  Rows(const Rows&) = delete;
  ~Rows() { PQclear(result_); }

  int size() const { return PQntuples(result_); }
  // Results are binary: integers are int8 (every query casts), big-endian.
  int64_t Int(int row, int col) const {
    if (PQgetisnull(result_, row, col) || PQgetlength(result_, row, col) != 8) return 0;
    uint64_t raw = 0;
    std::memcpy(&raw, PQgetvalue(result_, row, col), sizeof raw);
    return static_cast<int64_t>(be64toh(raw));
  }
  std::string Bytes(int row, int col) const {
    return std::string(PQgetvalue(result_, row, col),
                       static_cast<size_t>(PQgetlength(result_, row, col)));
  }
  uint64_t affected() const { return std::strtoull(PQcmdTuples(result_), nullptr, 10); }

 private:
  PGresult* result_;
};

PostgresJobStore::PostgresJobStore(Options options, std::string shown, std::string secret)
    : options_(std::move(options)), shown_(std::move(shown)), secret_(std::move(secret)) {}

PostgresJobStore::~PostgresJobStore() {
  MutexLock lock(&mu_);
  Disconnect();
}

int PostgresJobStore::SchemaVersion() { return kLatestVersion; }

Result<std::unique_ptr<PostgresJobStore>> PostgresJobStore::Open(Options options) {
  Result<std::string> uri_password = UriPassword(options.uri);
  if (!uri_password.ok()) return uri_password.status();
  std::string secret = options.password.empty() ? *uri_password : options.password;
  std::string shown = RedactDbUri(options.uri);
  std::unique_ptr<PostgresJobStore> store(
      new PostgresJobStore(std::move(options), std::move(shown), std::move(secret)));
  MutexLock lock(&store->mu_);
  Status connected = store->Connect();
  if (connected.code() == StatusCode::kUnavailable) {
    Log(LogLevel::kWarning, "job database unreachable at start", {{"error", connected.message()}});
  } else if (!connected.ok()) {
    return connected;
  }
  return store;
}

Status PostgresJobStore::Ping() {
  MutexLock lock(&mu_);
  return Run("SELECT 1", {}).status();
}

Status PostgresJobStore::Unreachable(const std::string& why) const {
  return Status::Unavailable("job database " + shown_ + " is unreachable: " + Scrub(why, secret_) +
                             "; job calls fail until it answers (the server keeps retrying)");
}

void PostgresJobStore::Disconnect() {
  PQfinish(conn_);
  conn_ = nullptr;
  broken_ = false;
}

Status PostgresJobStore::Connect() {
  if (conn_ != nullptr && !broken_ && PQstatus(conn_) == CONNECTION_OK) return Status::Ok();
  Disconnect();
  const Clock::time_point now = Clock::now();
  if (now < next_attempt_) return last_error_;
  const std::string application = ApplicationName();
  std::vector<const char*> keys = {"dbname", "connect_timeout", "application_name"};
  std::vector<const char*> values = {options_.uri.c_str(), "5", application.c_str()};
  if (!options_.password.empty()) {
    keys.push_back("password");
    values.push_back(options_.password.c_str());
  }
  keys.push_back(nullptr);
  values.push_back(nullptr);
  conn_ = PQconnectdbParams(keys.data(), values.data(), /*expand_dbname=*/1);
  // Notices ("relation already exists, skipping", a shutdown's WARNING) are
  // not ours to print: errors that matter come back as results.
  PQsetNoticeProcessor(
      conn_, [](void*, const char*) {}, nullptr);
  Status s =
      PQstatus(conn_) == CONNECTION_OK ? Setup() : Unreachable(Trimmed(PQerrorMessage(conn_)));
  if (s.ok()) {
    backoff_ = Clock::duration::zero();
    return s;
  }
  Disconnect();
  backoff_ = std::clamp<Clock::duration>(backoff_ * 2, kFirstBackoff, kMaxBackoff);
  next_attempt_ = now + backoff_;
  last_error_ = s;
  return s;
}

Status PostgresJobStore::Setup() {
  // The database notices a server whose machine vanished within ~25 s (not
  // the kernel default of 2 h), so its lock goes with it (ignored on a Unix
  // socket, where a dead peer is noticed at once).
  if (Status s = Exec("SET tcp_keepalives_idle = 10; SET tcp_keepalives_interval = 5; "
                      "SET tcp_keepalives_count = 3");
      !s.ok()) {
    return s;
  }
  const std::string lock = "SELECT pg_advisory_lock(" + std::to_string(kLockSpace) + ", " +
                           std::to_string(kMigrationLock) + ")";
  if (Status s = Exec(lock.c_str()); !s.ok()) return s;
  Status migrated = Migrate();
  const std::string unlock = "SELECT pg_advisory_unlock(" + std::to_string(kLockSpace) + ", " +
                             std::to_string(kMigrationLock) + ")";
  if (Status s = Exec(unlock.c_str()); !s.ok() && migrated.ok()) return s;
  if (!migrated.ok()) return migrated;
  return options_.exclusive ? TakeServerLock() : Status::Ok();
}

Status PostgresJobStore::Migrate() {
  if (Status s =
          Exec("CREATE TABLE IF NOT EXISTS swingplate_schema ("
               "version INTEGER PRIMARY KEY, migrated_at TIMESTAMPTZ NOT NULL DEFAULT now())");
      !s.ok()) {
    return s;
  }
  Result<Rows> current = Query("SELECT COALESCE(MAX(version), 0)::int8 FROM swingplate_schema", {});
  if (!current.ok()) return current.status();
  const int64_t version = current->Int(0, 0);
  if (version > kLatestVersion) {
    return Status::FailedPrecondition(
        "job database " + shown_ + " has schema version " + std::to_string(version) +
        ", newer than this server's " + std::to_string(kLatestVersion) +
        ": a newer swingplate-server migrated it; run that version (or a later one)");
  }
  for (const Migration& m : kMigrations) {
    if (m.version <= version) continue;
    Status s = Exec("BEGIN");
    if (s.ok()) s = Exec(m.sql);
    if (s.ok()) {
      s = Query("INSERT INTO swingplate_schema (version) VALUES ($1)", {Int(m.version)}).status();
    }
    if (s.ok()) s = Exec("COMMIT");
    if (!s.ok()) {
      if (!broken_) (void)Exec("ROLLBACK");
      return Status::FailedPrecondition("job database " + shown_ + ": migrating to version " +
                                        std::to_string(m.version) + ": " + s.message());
    }
    Log(LogLevel::kInfo, "job database migrated",
        {{"db", shown_}, {"version", std::to_string(m.version)}});
  }
  return Status::Ok();
}

Status PostgresJobStore::TakeServerLock() {
  Result<Rows> taken =
      Query("SELECT CASE WHEN pg_try_advisory_lock($1, $2) THEN 1 ELSE 0 END::int8",
            {Int(kLockSpace), Int(kServerLock)});
  if (!taken.ok()) return taken.status();
  if (taken->Int(0, 0) == 1) return Status::Ok();
  Result<Rows> holder = Query(
      "SELECT a.application_name FROM pg_locks l JOIN pg_stat_activity a ON a.pid = l.pid "
      "WHERE l.locktype = 'advisory' AND l.granted AND l.classid = $1 AND l.objid = $2 "
      "AND l.objsubid = 2",
      {Int(kLockSpace), Int(kServerLock)});
  const std::string name = holder.ok() && holder->size() > 0 ? holder->Bytes(0, 0) : "";
  return Status::FailedPrecondition(
      "job database " + shown_ + " is in use by another swingplate-server" +
      (name.empty() ? std::string() : " (" + name + ")") +
      ": a job's points run in the server that started it, so one server per database");
}

Status PostgresJobStore::Failure(const PGresult* result) {
  const std::string message = Scrub(
      Trimmed(result != nullptr ? PQresultErrorMessage(result) : PQerrorMessage(conn_)), secret_);
  const char* state = result != nullptr ? PQresultErrorField(result, PG_DIAG_SQLSTATE) : nullptr;
  const std::string code = state != nullptr ? state : "";
  last_sqlstate_ = code;
  // No SQLSTATE (libpq's own error: the socket closed), class 08
  // (connection exception), 57P01..03 (the server shutting down or
  // starting): the database is away; the next call connects again.
  if (PQstatus(conn_) != CONNECTION_OK || code.empty() || code.rfind("08", 0) == 0 ||
      code.rfind("57P0", 0) == 0) {
    broken_ = true;
    return Unreachable(message);
  }
  // XX001/XX002: PostgreSQL found a damaged page: lost data, as in SQLite.
  if (code == "XX001" || code == "XX002") return Status::DataLoss("job database: " + message);
  return Status::Internal("job database: " + message);
}

Status PostgresJobStore::Exec(const char* sql) {
  if (Status s = Connect(); !s.ok()) return s;
  PGresult* result = PQexec(conn_, sql);
  const ExecStatusType status = PQresultStatus(result);
  Status out =
      status == PGRES_COMMAND_OK || status == PGRES_TUPLES_OK ? Status::Ok() : Failure(result);
  PQclear(result);
  return out;
}

Result<PostgresJobStore::Rows> PostgresJobStore::Query(const char* sql,
                                                       std::initializer_list<Param> params) {
  last_sqlstate_.clear();
  if (Status s = Connect(); !s.ok()) return s;
  std::vector<const char*> values;
  std::vector<int> lengths, formats;
  for (const Param& p : params) {
    values.push_back(p.is_number ? p.number.c_str() : p.bytes.data() ? p.bytes.data() : "");
    lengths.push_back(p.is_number ? 0 : static_cast<int>(p.bytes.size()));
    formats.push_back(p.is_number ? 0 : 1);
  }
  PGresult* result =
      PQexecParams(conn_, sql, static_cast<int>(values.size()), nullptr, values.data(),
                   lengths.data(), formats.data(), /*resultFormat=binary*/ 1);
  const ExecStatusType status = PQresultStatus(result);
  if (status == PGRES_COMMAND_OK || status == PGRES_TUPLES_OK) return Rows(result);
  Status failure = Failure(result);
  PQclear(result);
  return failure;
}

bool PostgresJobStore::RetryOnNewConnection(int* attempts) {
  if (!broken_ || (*attempts)++ > 0) return false;
  Disconnect();
  next_attempt_ = Clock::time_point{};  // at once: the database may well be back
  return true;
}

Result<PostgresJobStore::Rows> PostgresJobStore::Run(const char* sql,
                                                     std::initializer_list<Param> params) {
  int attempts = 0;
  Result<Rows> rows = Query(sql, params);
  while (!rows.ok() && RetryOnNewConnection(&attempts)) rows = Query(sql, params);
  return rows;
}

Result<std::pair<StoredJob, bool>> PostgresJobStore::CreateJob(const StoredJob& job) {
  {
    MutexLock lock(&mu_);
    const std::string record = job.job.SerializeAsString();
    const std::string request = job.request.SerializeAsString();
    Result<Rows> inserted =
        Run("INSERT INTO jobs (job_id, owner, request_id, state, job, request) "
            "VALUES ($1, $2, $3, $4, $5, $6) ON CONFLICT (owner, request_id) DO NOTHING",
            {Bytes(job.job.job_id()), Bytes(job.owner), Bytes(job.job.request_id()),
             State(job.job.state()), Bytes(record), Bytes(request)});
    if (!inserted.ok()) return inserted.status();
    if (inserted->affected() == 1) return std::make_pair(job, true);
  }
  Result<std::optional<StoredJob>> existing = FindByRequestId(job.owner, job.job.request_id());
  if (!existing.ok()) return existing.status();
  if (!existing->has_value()) {  // removed since: the insert finds its place free again
    return CreateJob(job);
  }
  return std::make_pair(std::move(**existing), false);
}

Result<std::optional<StoredJob>> PostgresJobStore::GetJobWhere(
    const char* condition, std::initializer_list<Param> params) {
  MutexLock lock(&mu_);
  const std::string sql =
      std::string("SELECT job_id, job, request, owner FROM jobs WHERE ") + condition;
  Result<Rows> rows = Run(sql.c_str(), params);
  if (!rows.ok()) return rows.status();
  if (rows->size() == 0) return std::optional<StoredJob>();
  Result<StoredJob> job =
      ParseStoredJob(rows->Bytes(0, 0), rows->Bytes(0, 1), rows->Bytes(0, 2), rows->Bytes(0, 3));
  if (!job.ok()) return job.status();
  return std::optional<StoredJob>(std::move(job).value());
}

Result<std::optional<StoredJob>> PostgresJobStore::GetJob(std::string_view job_id) {
  return GetJobWhere("job_id = $1", {Bytes(job_id)});
}

Result<std::optional<StoredJob>> PostgresJobStore::FindByRequestId(std::string_view owner,
                                                                   std::string_view request_id) {
  return GetJobWhere("owner = $1 AND request_id = $2", {Bytes(owner), Bytes(request_id)});
}

Status PostgresJobStore::UpdateJob(const v1::Job& job) {
  MutexLock lock(&mu_);
  const std::string record = job.SerializeAsString();
  return Run("UPDATE jobs SET state = $1, job = $2 WHERE job_id = $3",
             {State(job.state()), Bytes(record), Bytes(job.job_id())})
      .status();
}

Result<uint64_t> PostgresJobStore::AddResult(const v1::Job& job, const v1::PointResult& result) {
  MutexLock lock(&mu_);
  int attempts = 0;
  Result<uint64_t> arrival = AddResultOnce(job, result);
  while (!arrival.ok() && RetryOnNewConnection(&attempts)) arrival = AddResultOnce(job, result);
  return arrival;
}

// One statement, so one round trip and its own transaction: the UPDATE
// takes the job row's lock and advances its arrival counter, so concurrent
// writers number their results without gaps; a point stored before makes the
// INSERT fail (unique_violation), which undoes the whole statement, and the
// first arrival is answered.
Result<uint64_t> PostgresJobStore::AddResultOnce(const v1::Job& job,
                                                 const v1::PointResult& result) {
  const std::string record = job.SerializeAsString();
  const std::string bytes = result.SerializeAsString();
  const int64_t index = static_cast<int64_t>(result.index());
  Result<Rows> added = Query(
      "WITH bump AS (UPDATE jobs SET next_arrival = next_arrival + 1, state = $3, job = $4, "
      "result_bytes = result_bytes + $5 WHERE job_id = $1 RETURNING next_arrival - 1 AS arrival) "
      "INSERT INTO results (job_id, point_index, arrival, result) "
      "SELECT $1, $2, arrival, $6 FROM bump RETURNING arrival::int8",
      {Bytes(job.job_id()), Int(index), State(job.state()), Bytes(record),
       Int(static_cast<int64_t>(bytes.size())), Bytes(bytes)});
  if (added.ok() && added->size() == 0) {
    return Status::NotFound("job database: no job " + job.job_id() + " to add to");
  }
  if (added.ok()) return static_cast<uint64_t>(added->Int(0, 0));
  if (last_sqlstate_ != "23505") return added.status();  // not unique_violation
  Result<Rows> first =
      Query("SELECT arrival::int8 FROM results WHERE job_id = $1 AND point_index = $2",
            {Bytes(job.job_id()), Int(index)});
  if (!first.ok()) return first.status();
  if (first->size() == 0) return added.status();
  return static_cast<uint64_t>(first->Int(0, 0));
}

Result<std::vector<StoredResult>> PostgresJobStore::ResultsByArrival(std::string_view job_id,
                                                                     uint64_t from, size_t limit) {
  MutexLock lock(&mu_);
  Result<Rows> rows =
      Run("SELECT arrival::int8, result, point_index::int8 FROM results WHERE job_id = $1 AND "
          "arrival >= $2 ORDER BY arrival LIMIT $3",
          {Bytes(job_id), Int(static_cast<int64_t>(from)), Int(static_cast<int64_t>(limit))});
  if (!rows.ok()) return rows.status();
  std::vector<StoredResult> out(static_cast<size_t>(rows->size()));
  for (int i = 0; i < rows->size(); ++i) {
    out[i].arrival = static_cast<uint64_t>(rows->Int(i, 0));
    if (!out[i].result.ParseFromString(rows->Bytes(i, 1))) {
      return DamagedResult(job_id, rows->Int(i, 2));
    }
  }
  return out;
}

Result<std::vector<v1::PointResult>> PostgresJobStore::ResultsByIndex(std::string_view job_id,
                                                                      uint64_t start, size_t limit,
                                                                      uint64_t max_bytes,
                                                                      uint64_t* next) {
  *next = 0;
  MutexLock lock(&mu_);
  // One row more than asked tells whether anything follows.
  Result<Rows> rows =
      Run("SELECT point_index::int8, result FROM results WHERE job_id = $1 AND point_index >= $2 "
          "ORDER BY point_index LIMIT $3",
          {Bytes(job_id), Int(static_cast<int64_t>(start)), Int(static_cast<int64_t>(limit) + 1)});
  if (!rows.ok()) return rows.status();
  std::vector<v1::PointResult> out;
  uint64_t bytes = 0;
  for (int i = 0; i < rows->size(); ++i) {
    const std::string blob = rows->Bytes(i, 1);
    if (out.size() == limit || (!out.empty() && bytes + blob.size() > max_bytes)) {
      *next = static_cast<uint64_t>(rows->Int(i, 0));
      break;
    }
    v1::PointResult r;
    if (!r.ParseFromString(blob)) return DamagedResult(job_id, rows->Int(i, 0));
    bytes += blob.size();
    out.push_back(std::move(r));
  }
  return out;
}

Result<std::vector<uint64_t>> PostgresJobStore::StoredPointIndices(std::string_view job_id) {
  MutexLock lock(&mu_);
  Result<Rows> rows =
      Run("SELECT point_index::int8 FROM results WHERE job_id = $1 ORDER BY point_index",
          {Bytes(job_id)});
  if (!rows.ok()) return rows.status();
  std::vector<uint64_t> out(static_cast<size_t>(rows->size()));
  for (int i = 0; i < rows->size(); ++i) out[i] = static_cast<uint64_t>(rows->Int(i, 0));
  return out;
}

Result<JobPage> PostgresJobStore::ListJobs(v1::JobState state, size_t page_size,
                                           std::string_view page_token,
                                           std::optional<std::string_view> owner) {
  Result<int64_t> after = ParsePageToken(page_token);
  if (!after.ok()) return after.status();
  MutexLock lock(&mu_);
  Result<Rows> rows =
      Run("SELECT seq::int8, job_id, job, request, owner, request_id, state::int8 FROM jobs "
          "WHERE seq > $1 AND ($2 = 0 OR state = $2) AND ($3 = 0 OR owner = $4) "
          "ORDER BY seq LIMIT $5",
          {Int(*after), State(state), Int(owner.has_value()), Bytes(owner.value_or("")),
           Int(static_cast<int64_t>(page_size) + 1)});
  if (!rows.ok()) return rows.status();
  JobPage page;
  int64_t last = *after;
  for (int i = 0; i < rows->size(); ++i) {
    if (page.jobs.size() == page_size) {
      page.next_page_token = std::to_string(last);
      break;
    }
    Result<StoredJob> job =
        ParseStoredJob(rows->Bytes(i, 1), rows->Bytes(i, 2), rows->Bytes(i, 3), rows->Bytes(i, 4));
    if (job.ok()) {
      page.jobs.push_back(std::move(job->job));
    } else {
      page.jobs.push_back(
          ListedFromColumns(rows->Bytes(i, 1), rows->Bytes(i, 5), rows->Int(i, 6), job.status()));
    }
    last = rows->Int(i, 0);
  }
  return page;
}

Result<std::vector<StoredJob>> PostgresJobStore::UnfinishedJobs() {
  MutexLock lock(&mu_);
  Result<Rows> rows =
      Run("SELECT job_id, job, request, owner FROM jobs WHERE state IN ($1, $2) ORDER BY seq",
          {State(v1::JOB_STATE_QUEUED), State(v1::JOB_STATE_RUNNING)});
  if (!rows.ok()) return rows.status();
  std::vector<StoredJob> out;
  for (int i = 0; i < rows->size(); ++i) {
    Result<StoredJob> job =
        ParseStoredJob(rows->Bytes(i, 0), rows->Bytes(i, 1), rows->Bytes(i, 2), rows->Bytes(i, 3));
    if (!job.ok()) {  // not resumed; GetJob answers DATA_LOSS for it, the others resume
      Log(LogLevel::kError, "job not resumed", {{"error", job.status().message()}});
      continue;
    }
    if (!IsTerminal(job->job.state())) out.push_back(std::move(job).value());
  }
  return out;
}

Result<uint64_t> PostgresJobStore::JobBytes(std::string_view job_id) {
  MutexLock lock(&mu_);
  Result<Rows> rows =
      Run("SELECT COALESCE(SUM(octet_length(job) + octet_length(request) + result_bytes), 0)::int8 "
          "FROM jobs WHERE job_id = $1",
          {Bytes(job_id)});
  if (!rows.ok()) return rows.status();
  return static_cast<uint64_t>(rows->Int(0, 0));
}

Result<uint64_t> PostgresJobStore::TotalBytes() {
  MutexLock lock(&mu_);
  Result<Rows> rows =
      Run("SELECT COALESCE(SUM(octet_length(job) + octet_length(request) + result_bytes), 0)::int8 "
          "FROM jobs",
          {});
  if (!rows.ok()) return rows.status();
  return static_cast<uint64_t>(rows->Int(0, 0));
}

Result<std::vector<FinishedJobInfo>> PostgresJobStore::FinishedJobs() {
  MutexLock lock(&mu_);
  Result<Rows> rows =
      Run("SELECT job, (octet_length(job) + octet_length(request) + result_bytes)::int8 FROM jobs "
          "WHERE state IN ($1, $2, $3)",
          {State(v1::JOB_STATE_SUCCEEDED), State(v1::JOB_STATE_FAILED),
           State(v1::JOB_STATE_CANCELLED)});
  if (!rows.ok()) return rows.status();
  std::vector<FinishedJobInfo> out;
  for (int i = 0; i < rows->size(); ++i) {
    v1::Job job;
    if (!job.ParseFromString(rows->Bytes(i, 0))) continue;  // kept for inspection
    out.push_back({job.job_id(), job.finished_unix_s(), static_cast<uint64_t>(rows->Int(i, 1))});
  }
  SortByFinish(&out);
  return out;
}

Result<bool> PostgresJobStore::DeleteFinishedJob(std::string_view job_id) {
  MutexLock lock(&mu_);
  // Its results go with it (ON DELETE CASCADE), in the same statement.
  Result<Rows> deleted = Run("DELETE FROM jobs WHERE job_id = $1 AND state IN ($2, $3, $4)",
                             {Bytes(job_id), State(v1::JOB_STATE_SUCCEEDED),
                              State(v1::JOB_STATE_FAILED), State(v1::JOB_STATE_CANCELLED)});
  if (!deleted.ok()) return deleted.status();
  return deleted->affected() > 0;
}

}  // namespace swingplate::service
