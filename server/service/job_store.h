// JobStore: where jobs and their point results live, so that they outlive the
// client's connection and the server process. The job manager writes every
// finished point as it finishes (one transaction each), so a crash loses no
// finished point, and reads what is stored to resume unfinished jobs.
// SqliteJobStore (sqlite_job_store.h: one file, one server) and
// PostgresJobStore (postgres_job_store.h: a database server) implement it.
//
// Each result has two numbers: its point index in the job's plan and its
// arrival index (0, 1, 2, ... in the order the results were stored; WatchJob
// resumes by arrival index).
//
// A stored message that does not parse fails only its own job: the calls that
// read it answer DATA_LOSS naming the job (and the point), ListJobs lists such
// a job from its columns with the problem as its error, and UnfinishedJobs
// skips it.
//
// Thread safety: implementations must allow calls from any thread.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "status/status.h"
#include "swingplate/v1/service.pb.h"

namespace swingplate::service {

struct StoredJob {
  v1::Job job;
  v1::SubmitJobRequest request;
  // The principal that submitted it (authenticator.h); "" without
  // authentication and for jobs stored before ownership existed.
  std::string owner;
};

struct StoredResult {
  uint64_t arrival = 0;
  v1::PointResult result;
};

// A terminal job as retention sees it.
struct FinishedJobInfo {
  std::string job_id;
  double finished_unix_s = 0;
  uint64_t bytes = 0;  // as JobBytes()
};

struct JobPage {
  std::vector<v1::Job> jobs;
  std::string next_page_token;  // empty: no more
};

// QUEUED and RUNNING are unfinished; the others are terminal.
inline bool IsTerminal(v1::JobState state) {
  return state == v1::JOB_STATE_SUCCEEDED || state == v1::JOB_STATE_FAILED ||
         state == v1::JOB_STATE_CANCELLED;
}

class JobStore {
 public:
  virtual ~JobStore() = default;

  // Whether the store's database answers (a PostgreSQL server may be away:
  // calls answer UNAVAILABLE meanwhile; the store reconnects on a call). A
  // SQLite file has nothing to check. The job service's health follows it.
  virtual Status Ping() { return Status::Ok(); }

  // Inserts `job` unless a job with the same owner and request_id exists.
  // Returns the stored job and whether this call created it.
  virtual Result<std::pair<StoredJob, bool>> CreateJob(const StoredJob& job) = 0;
  virtual Result<std::optional<StoredJob>> GetJob(std::string_view job_id) = 0;
  // request_id is unique per owner: idempotency per principal.
  virtual Result<std::optional<StoredJob>> FindByRequestId(std::string_view owner,
                                                           std::string_view request_id) = 0;
  // Overwrites the job's status fields (state, progress, times, error).
  virtual Status UpdateJob(const v1::Job& job) = 0;

  // Stores a finished point and `job` (its updated progress) in one
  // transaction; storing a point index twice keeps the first. Returns the
  // result's arrival index.
  virtual Result<uint64_t> AddResult(const v1::Job& job, const v1::PointResult& result) = 0;
  // Results with arrival index >= from, in arrival order, at most `limit`.
  virtual Result<std::vector<StoredResult>> ResultsByArrival(std::string_view job_id, uint64_t from,
                                                             size_t limit) = 0;
  // Results with point index >= start, by point index, at most `limit` and
  // (after the first) at most `max_bytes` of serialized results. `*next` gets
  // the point index to continue from, or 0 when nothing further is stored.
  virtual Result<std::vector<v1::PointResult>> ResultsByIndex(std::string_view job_id,
                                                              uint64_t start, size_t limit,
                                                              uint64_t max_bytes,
                                                              uint64_t* next) = 0;
  virtual Result<std::vector<uint64_t>> StoredPointIndices(std::string_view job_id) = 0;

  // Jobs in creation order, optionally of one state and of one owner
  // (nullopt: every owner), paginated by an opaque token.
  virtual Result<JobPage> ListJobs(v1::JobState state, size_t page_size,
                                   std::string_view page_token,
                                   std::optional<std::string_view> owner) = 0;
  // Jobs QUEUED or RUNNING (to resume at startup, and for the concurrency limit).
  virtual Result<std::vector<StoredJob>> UnfinishedJobs() = 0;

  // Bytes of the stored messages (job, request and results) of one job, and
  // of all jobs: what the storage quotas count (service_limits.h).
  virtual Result<uint64_t> JobBytes(std::string_view job_id) = 0;
  virtual Result<uint64_t> TotalBytes() = 0;

  // Terminal jobs whose record can be read, the earliest finished first.
  virtual Result<std::vector<FinishedJobInfo>> FinishedJobs() = 0;
  // Removes a terminal job and its results in one transaction; false (nothing
  // removed) when there is no such job or it is not terminal.
  virtual Result<bool> DeleteFinishedJob(std::string_view job_id) = 0;
};

}  // namespace swingplate::service
