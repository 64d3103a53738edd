// JobManager: runs jobs (a sweep or one scenario submitted with SubmitJob) on
// the shared worker pool and keeps the JobStore current: every finished point
// is committed as it finishes, together with the job's progress; state changes
// (RUNNING, SUCCEEDED, FAILED, CANCELLED) are committed when they happen. At
// startup ResumeUnfinished() restarts QUEUED/RUNNING jobs, skipping the points
// already stored. Pause() (server shutdown) stops the running points without
// changing the jobs' stored state, so they resume at the next start.
//
// Watchers (WatchJob streams) subscribe to a job and are woken after each
// stored result and state change; they read what they need from the store.
//
// Limits (service_limits.h): Submit() refuses a job whose bound (job_cost.h)
// is over max_samples_per_call or max_job_bytes, or would bring the database
// over max_stored_job_bytes; a point that would take a job's stored bytes over
// max_job_bytes fails the job. A housekeeping thread (started by the
// constructor, joined by Pause()) fails a job whose running time, counted
// across restarts (Progress.elapsed_s), reaches max_job_wall_s: it ends FAILED
// with an error naming the limit, its finished points kept.
//
// Retention: the same thread removes finished jobs (SUCCEEDED, FAILED,
// CANCELLED) whose finish is older than JobRetention::max_age_s, and, while
// the database holds more than JobRetention::max_bytes, the earliest finished
// ones; never a job that is still running (a cancelled one whose points are
// still stopping included) and never a record it cannot read. It runs at
// start, after every job that ends, and periodically (every max_age_s / 4,
// between 0.1 s and 60 s). Watchers of a removed job end with NOT_FOUND.
//
// Thread safety: all public methods may be called from any thread.
#pragma once

#include <grpcpp/support/status.h>

#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "service/job_cost.h"
#include "service/job_store.h"
#include "service/service_environment.h"
#include "sync/mutex.h"

namespace swingplate::service {

// What finished jobs the store keeps (0: no limit of that kind).
struct JobRetention {
  double max_age_s = 7 * 86400.0;
  uint64_t max_bytes = uint64_t{4} << 30;
};

class JobManager {
 public:
  JobManager(JobStore* store, const ServiceEnvironment* env, JobRetention retention = {});
  ~JobManager();  // Pause()s

  // Validates the request (every point), then creates the job owned by
  // `owner` or, for a request_id `owner` used before, returns the existing
  // one. Slow for big sweeps: call it on a worker, not on a gRPC thread.
  grpc::Status Submit(const v1::SubmitJobRequest& request, const std::string& owner, v1::Job* job);
  grpc::Status Cancel(const std::string& job_id, v1::Job* job);

  // Restarts every unfinished job found in the store that is not running
  // here (at start). When it fails (the database away), or a job paused
  // because its point could not be stored (the database away: it ended
  // here but is still RUNNING in the store), ResumeIfWanted() does it again.
  Status ResumeUnfinished();
  // ResumeUnfinished() if one is due (above); called whenever the store
  // answers (store_monitor.h).
  Status ResumeIfWanted();
  // Stops all running points; the jobs stay unfinished in the store.
  void Pause();

  using Wake = std::function<void()>;
  // `*token` is written before any wake can run (Unsubscribe needs it).
  void Subscribe(const std::string& job_id, Wake wake, uint64_t* token);
  void Unsubscribe(uint64_t token);

  // True after Pause(): watchers end their streams (UNAVAILABLE) so clients
  // resume elsewhere.
  bool paused() const;
  JobStore* store() const { return store_; }
  size_t running() const;

 private:
  struct RunningJob;
  using Clock = std::chrono::steady_clock;
  // Builds and checks the plan (every point) and the job's cost bound.
  grpc::Status Validate(const v1::SubmitJobRequest& request, SweepPlan* plan, JobCost* cost) const;
  // max_stored_job_bytes for a new job of `cost`.
  grpc::Status CheckStoreQuota(const JobCost& cost);
  Clock::time_point WallDeadline(double elapsed_before_s) const;
  void Housekeep();  // the housekeeping thread's loop
  void ExpireOverdue(Clock::time_point now);
  Clock::duration RetentionPeriod() const;
  void ApplyRetention();
  bool IsRunning(const std::string& job_id) const;
  // Starts (or resumes) `stored`; its plan was validated when it was submitted.
  Status Start(const StoredJob& stored);
  void RunJobPoint(const std::shared_ptr<RunningJob>& job, uint64_t index);
  void Finished(const std::shared_ptr<RunningJob>& job, bool stopped);
  void Notify(const std::string& job_id);

  JobStore* store_;
  const ServiceEnvironment* env_;
  const JobRetention retention_;

  mutable Mutex mu_;
  std::map<std::string, std::shared_ptr<RunningJob>> running_ GUARDED_BY(mu_);
  bool paused_ GUARDED_BY(mu_) = false;
  Mutex submit_mu_
      ACQUIRED_BEFORE(mu_);  // one submission at a time: the concurrency limit is exact
  struct Watcher {
    std::string job_id;
    Wake wake;
  };
  std::map<uint64_t, Watcher> watchers_ GUARDED_BY(mu_);
  uint64_t next_token_ GUARDED_BY(mu_) = 1;
  CondVar housekeeping_cv_;                    // with mu_: paused_, running_ or retention_due_
  bool retention_due_ GUARDED_BY(mu_) = true;  // a job ended since the last pass (or start)
  std::atomic<bool> resume_wanted_{false};     // ResumeUnfinished failed, or a job paused
  Mutex housekeeper_mu_;                       // joins the thread once
  std::thread housekeeper_;                    // last: started when the rest exists
};

}  // namespace swingplate::service
