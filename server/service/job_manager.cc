#include "service/job_manager.h"

#include <google/protobuf/util/message_differencer.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <random>
#include <vector>

#include "service/call_guard.h"
#include "service/call_log.h"
#include "service/job_cost.h"
#include "service/point_runner.h"
#include "service/progress_clock.h"
#include "service/rpc_errors.h"
#include "service/sweep_plan.h"
#include "service/task_window.h"
#include "solver/work_bound.h"
#include "text/excerpt.h"

namespace swingplate::service {
namespace {

constexpr size_t kMaxRequestIdLength = 128;
// The housekeeping thread looks at least this often (deadlines wake it sooner).
constexpr std::chrono::seconds kHousekeepingPeriod{60};

double UnixNow() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

// A job that ends (failed, cancelled) keeps its progress but no estimate of
// the time left (a cancelled job's JSON showed one).
void EndJob(v1::Job* job, v1::JobState state) {
  job->set_state(state);
  job->set_finished_unix_s(UnixNow());
  job->mutable_progress()->clear_estimated_remaining_s();
}

std::string NewJobId() {
  static Mutex mu;
  static std::mt19937_64 rng{std::random_device{}()};
  MutexLock lock(&mu);
  char buf[24];
  std::snprintf(buf, sizeof buf, "job-%016llx", static_cast<unsigned long long>(rng()));
  return buf;
}

// The job's plan and point options from its request (field paths as in the request).
grpc::Status BuildJobPlan(const v1::SubmitJobRequest& request, const ServiceLimits& limits,
                          SweepPlan* plan, PointOptions* options) {
  switch (request.work_case()) {
    case v1::SubmitJobRequest::kSweep: {
      const v1::PointRange* range = request.has_point_range() ? &request.point_range() : nullptr;
      if (grpc::Status s = SweepPlan::Build(request.sweep(), "sweep", limits, plan, range); !s.ok())
        return s;
      break;
    }
    case v1::SubmitJobRequest::kScenario:
      if (request.has_point_range()) return InvalidArgument("point_range", "only with a sweep");
      *plan = SweepPlan::Single(request.scenario(), "scenario");
      break;
    case v1::SubmitJobRequest::WORK_NOT_SET:
      return InvalidArgument("work", "set sweep or scenario");
  }
  options->limits = limits;
  options->history = WantsHistory(request.history());
  if (options->history) {
    Violations violations;
    options->layout = ParseHistoryOptions(request.history(), "history", &violations);
    if (!violations.empty()) return violations.ToStatus();
    return CheckPointOptions(*options);
  }
  return grpc::Status::OK;
}

grpc::Status FromStore(const Status& s) { return ToGrpcStatus(s, ""); }

}  // namespace

struct JobManager::RunningJob {
  RunningJob(SweepPlan p, PointOptions o, const v1::Job& j, uint64_t done_before,
             uint64_t bytes_bound, uint64_t bytes_stored, Clock::time_point wall_deadline)
      : plan(std::move(p)),
        options(std::move(o)),
        clock(plan.size(), done_before, j.progress().elapsed_s()),
        bound(bytes_bound),
        deadline(wall_deadline),
        job(j),
        done(done_before),
        stored(bytes_stored) {}

  const SweepPlan plan;
  const PointOptions options;
  const ProgressClock clock;
  const uint64_t bound;              // bytes it may store (job_cost.h)
  const Clock::time_point deadline;  // max_job_wall_s
  std::atomic<bool> stop{false};
  std::shared_ptr<TaskWindow> window GUARDED_BY(mu);

  Mutex mu;  // guards the fields below and orders this job's store writes
  v1::Job job GUARDED_BY(mu);
  uint64_t done GUARDED_BY(mu);
  uint64_t stored GUARDED_BY(mu);  // bytes stored so far
  std::string error GUARDED_BY(mu);
  bool cancelled GUARDED_BY(mu) = false;
  bool paused GUARDED_BY(mu) = false;
  bool database_away GUARDED_BY(mu) = false;  // paused: a point could not be stored
};

JobManager::JobManager(JobStore* store, const ServiceEnvironment* env, JobRetention retention)
    : store_(store), env_(env), retention_(retention) {
  housekeeper_ = std::thread([this] { Housekeep(); });
}

JobManager::~JobManager() { Pause(); }

JobManager::Clock::time_point JobManager::WallDeadline(double elapsed_before_s) const {
  // Capped at a year so that the time point cannot overflow.
  const double left = std::clamp(env_->limits.max_job_wall_s - elapsed_before_s, 0.0, 3.2e7);
  return Clock::now() +
         std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(left));
}

void JobManager::Housekeep() {
  mu_.Lock();
  Clock::time_point next_retention = Clock::now();
  while (!paused_) {
    Clock::time_point next = std::min(next_retention, Clock::now() + kHousekeepingPeriod);
    for (const auto& [id, job] : running_) {
      if (!job->stop.load()) next = std::min(next, job->deadline);
    }
    if (!retention_due_) housekeeping_cv_.WaitUntil(&mu_, next);
    if (paused_) break;
    const bool retain = retention_due_ || Clock::now() >= next_retention;
    retention_due_ = false;
    mu_.Unlock();
    // An exception (bad_alloc) is logged by the guard; the thread goes on.
    (void)Guard("job housekeeping", [&] {
      ExpireOverdue(Clock::now());
      if (retain) ApplyRetention();
    });
    if (retain) next_retention = Clock::now() + RetentionPeriod();
    mu_.Lock();
  }
  mu_.Unlock();
}

JobManager::Clock::duration JobManager::RetentionPeriod() const {
  const double s = retention_.max_age_s > 0 ? std::clamp(retention_.max_age_s / 4, 0.1, 60.0) : 60;
  return std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s));
}

bool JobManager::IsRunning(const std::string& job_id) const {
  MutexLock lock(&mu_);
  return running_.count(job_id) > 0;
}

void JobManager::ApplyRetention() {
  if (retention_.max_age_s <= 0 && retention_.max_bytes == 0) return;
  Result<std::vector<FinishedJobInfo>> finished = store_->FinishedJobs();
  Result<uint64_t> total = finished.ok() ? store_->TotalBytes() : finished.status();
  if (!total.ok()) {
    Log(LogLevel::kError, "job retention failed", {{"error", total.status().message()}});
    return;
  }
  const double now = UnixNow();
  uint64_t bytes = *total;
  for (const FinishedJobInfo& job : *finished) {  // the earliest finished first
    // A job whose finish time is unknown (0: a record written before it was
    // stored; sorted first) is never old: only the size limit removes it.
    const bool unknown = job.finished_unix_s <= 0;
    const bool old =
        retention_.max_age_s > 0 && !unknown && now - job.finished_unix_s > retention_.max_age_s;
    const bool over = retention_.max_bytes > 0 && bytes > retention_.max_bytes;
    if (!old && !over) {
      if (unknown) continue;
      break;  // every later job is newer, and the total only falls
    }
    if (IsRunning(job.job_id)) continue;
    Result<bool> removed = store_->DeleteFinishedJob(job.job_id);
    if (!removed.ok()) {
      Log(LogLevel::kError, "job retention failed", {{"error", removed.status().message()}});
      return;
    }
    if (!*removed) continue;
    bytes -= std::min(bytes, job.bytes);
    Log(LogLevel::kInfo, "job removed",
        {{"job_id", job.job_id},
         {"reason", old ? "age" : "size"},
         {"bytes", std::to_string(job.bytes)}});
    Notify(job.job_id);
  }
}

void JobManager::ExpireOverdue(Clock::time_point now) {
  std::vector<std::shared_ptr<RunningJob>> overdue;
  {
    MutexLock lock(&mu_);
    for (const auto& [id, job] : running_) {
      if (job->deadline <= now && !job->stop.load()) overdue.push_back(job);
    }
  }
  for (const std::shared_ptr<RunningJob>& job : overdue) {
    std::shared_ptr<TaskWindow> window;
    {
      MutexLock lock(&job->mu);
      if (job->cancelled || job->paused || job->stop.load()) continue;
      // Finished() turns the job FAILED with this error; the points stored
      // before are kept, the ones running now are stopped within a step.
      job->error = "max_job_wall_s: the job ran for " +
                   FormatNumber(job->clock.Make(job->done).elapsed_s()) + " s, limit " +
                   FormatNumber(env_->limits.max_job_wall_s) + " s; " + std::to_string(job->done) +
                   " of " + std::to_string(job->clock.total()) + " points finished and are kept";
      job->stop.store(true);
      window = job->window;
      Log(LogLevel::kWarning, "job over its wall time", {{"job_id", job->job.job_id()}});
    }
    if (window) window->Stop();
  }
}

grpc::Status JobManager::Validate(const v1::SubmitJobRequest& request, SweepPlan* plan,
                                  JobCost* cost) const {
  PointOptions options;
  if (grpc::Status s = BuildJobPlan(request, env_->limits, plan, &options); !s.ok()) return s;
  if (grpc::Status s = plan->ValidatePoints(env_->limits); !s.ok()) return s;
  *cost = BoundJobCost(request, *plan, options);
  return CheckJobCost(*cost, env_->limits);
}

grpc::Status JobManager::CheckStoreQuota(const JobCost& cost) {
  Result<uint64_t> stored = store_->TotalBytes();
  if (!stored.ok()) return FromStore(stored.status());
  uint64_t reserved = 0;  // what running jobs may still add
  {
    MutexLock lock(&mu_);
    for (const auto& [id, job] : running_) {
      MutexLock job_lock(&job->mu);
      if (job->bound > job->stored) reserved = SaturatingAdd(reserved, job->bound - job->stored);
    }
  }
  const uint64_t total = SaturatingAdd(SaturatingAdd(*stored, reserved), cost.bytes);
  if (total <= env_->limits.max_stored_job_bytes) return grpc::Status::OK;
  return ResourceExhausted(
      "max_stored_job_bytes",
      "the job database holds " + std::to_string(*stored) + " bytes and running jobs may add " +
          std::to_string(reserved) + "; this job may store up to " + std::to_string(cost.bytes) +
          ", limit " + std::to_string(env_->limits.max_stored_job_bytes) +
          "; wait for running jobs, or for finished ones to be removed (retention)");
}

grpc::Status JobManager::Submit(const v1::SubmitJobRequest& request, const std::string& owner,
                                v1::Job* job) {
  if (request.request_id().empty()) {
    return InvalidArgument("request_id", "is required (a client-chosen idempotency key)");
  }
  if (request.request_id().size() > kMaxRequestIdLength) {
    return InvalidArgument("request_id", "must be at most 128 characters");
  }
  auto same_request = [&request](const StoredJob& existing, v1::Job* out) {
    if (!google::protobuf::util::MessageDifferencer::Equals(existing.request, request)) {
      return grpc::Status(
          grpc::StatusCode::ALREADY_EXISTS,
          "request_id: already used by " + existing.job.job_id() + " for a different request");
    }
    *out = existing.job;
    return grpc::Status::OK;
  };
  Result<std::optional<StoredJob>> existing = store_->FindByRequestId(owner, request.request_id());
  if (!existing.ok()) return FromStore(existing.status());
  if (existing->has_value()) return same_request(**existing, job);

  SweepPlan plan;
  JobCost cost;
  if (grpc::Status s = Validate(request, &plan, &cost); !s.ok()) return s;

  MutexLock submit_lock(&submit_mu_);
  {
    MutexLock lock(&mu_);
    if (paused_) return grpc::Status(grpc::StatusCode::UNAVAILABLE, "server is shutting down");
    if (running_.size() >= env_->limits.max_concurrent_jobs) {
      return ResourceExhausted("max_concurrent_jobs",
                               std::to_string(running_.size()) + " jobs are running, limit " +
                                   std::to_string(env_->limits.max_concurrent_jobs));
    }
  }
  if (grpc::Status s = CheckStoreQuota(cost); !s.ok()) return s;
  StoredJob stored;
  stored.request = request;
  stored.owner = owner;
  stored.job.set_job_id(NewJobId());
  stored.job.set_request_id(request.request_id());
  stored.job.set_label(request.label());
  stored.job.set_state(v1::JOB_STATE_QUEUED);
  stored.job.mutable_progress()->set_total(plan.size());
  stored.job.set_created_unix_s(UnixNow());
  Result<std::pair<StoredJob, bool>> created = store_->CreateJob(stored);
  if (!created.ok()) return FromStore(created.status());
  if (!created->second) return same_request(created->first, job);  // a concurrent twin won
  if (Status s = Start(created->first); !s.ok()) return FromStore(s);
  Log(LogLevel::kInfo, "job submitted",
      {{"job_id", stored.job.job_id()}, {"owner", owner}, {"points", std::to_string(plan.size())}});
  Result<std::optional<StoredJob>> now = store_->GetJob(stored.job.job_id());
  *job = now.ok() && now->has_value() ? (*now)->job : stored.job;
  return grpc::Status::OK;
}

Status JobManager::Start(const StoredJob& stored) {
  SweepPlan plan;
  PointOptions options;
  v1::Job job = stored.job;
  if (grpc::Status s = BuildJobPlan(stored.request, env_->limits, &plan, &options); !s.ok()) {
    EndJob(&job, v1::JOB_STATE_FAILED);
    job.set_error(s.error_message());
    return store_->UpdateJob(job);
  }
  Result<std::vector<uint64_t>> stored_points = store_->StoredPointIndices(job.job_id());
  if (!stored_points.ok()) return stored_points.status();
  std::vector<uint64_t> pending;
  pending.reserve(plan.size() - std::min<uint64_t>(plan.size(), stored_points->size()));
  size_t s = 0;
  for (uint64_t i = plan.first(); i < plan.first() + plan.size(); ++i) {  // sweep indices
    while (s < stored_points->size() && (*stored_points)[s] < i) ++s;
    if (s < stored_points->size() && (*stored_points)[s] == i) continue;
    pending.push_back(i);
  }
  const uint64_t done_before = plan.size() - pending.size();
  Result<uint64_t> bytes = store_->JobBytes(job.job_id());
  if (!bytes.ok()) return bytes.status();
  const JobCost cost = BoundJobCost(stored.request, plan, options);
  job.set_state(v1::JOB_STATE_RUNNING);
  if (job.started_unix_s() == 0) job.set_started_unix_s(UnixNow());
  auto running =
      std::make_shared<RunningJob>(std::move(plan), std::move(options), job, done_before,
                                   cost.bytes, *bytes, WallDeadline(job.progress().elapsed_s()));
  {
    MutexLock lock(&running->mu);  // not shared yet; the analysis wants it
    running->job.mutable_progress()->CopyFrom(running->clock.Make(done_before));
    if (Status st = store_->UpdateJob(running->job); !st.ok()) return st;
  }
  {
    MutexLock lock(&mu_);
    if (paused_) return Status::Ok();  // stays RUNNING in the store; resumes next start
    // Resumed while it runs (ResumeUnfinished after the database came back,
    // racing with Submit): it runs once.
    if (running_.count(job.job_id()) > 0) return Status::Ok();
    running_[job.job_id()] = running;
  }
  housekeeping_cv_.NotifyAll();  // a new deadline
  std::shared_ptr<TaskWindow> window = TaskWindow::Create(
      env_->pool, std::move(pending), env_->pool->size() + 1,
      [this, running](uint64_t i) { RunJobPoint(running, i); },
      [this, running](bool stopped) { Finished(running, stopped); });
  {
    MutexLock lock(&running->mu);
    running->window = window;
  }
  window->Pump();
  Notify(job.job_id());
  return Status::Ok();
}

void JobManager::RunJobPoint(const std::shared_ptr<RunningJob>& job, uint64_t index) {
  if (job->stop.load()) return;
  v1::PointResult result;
  grpc::Status s = Guard(
      "job point", [&] { return RunPoint(job->plan, index, job->options, &job->stop, &result); });
  if (job->stop.load() && result.summary().status() == v1::RUN_STATUS_CANCELLED) return;
  std::string job_id;
  std::shared_ptr<TaskWindow> window;
  bool database_away = false;
  {
    MutexLock lock(&job->mu);
    job_id = job->job.job_id();
    window = job->window;
    // A point that finishes after the cancel is not recorded: the job's
    // results are exactly those stored before it turned CANCELLED (under
    // this mutex), so a watcher that sees the final state has seen them all
    // and GetJobResults returns the same set.
    if (job->cancelled) return;
    const uint64_t bytes = result.ByteSizeLong();
    if (s.ok() && job->stored + bytes > env_->limits.max_job_bytes) {
      s = ResourceExhausted("max_job_bytes",
                            "point " + std::to_string(index) + " would bring the job's stored " +
                                "results to " + std::to_string(job->stored + bytes) +
                                " bytes, limit " + std::to_string(env_->limits.max_job_bytes));
    }
    if (s.ok()) {
      ++job->done;
      *job->job.mutable_progress() = job->clock.Make(job->done);
      Result<uint64_t> stored = store_->AddResult(job->job, result);
      if (stored.ok()) {
        job->stored += bytes;
      } else if (stored.status().code() == StatusCode::kUnavailable) {
        // The database is away: the job pauses here (it stays RUNNING in
        // the store) and resumes when the database answers again
        // (ResumeUnfinished); this point runs again then.
        --job->done;
        job->paused = true;
        job->database_away = true;
        database_away = true;
      } else {
        s = FromStore(stored.status());
      }
    }
    if (!s.ok() && job->error.empty()) job->error = s.error_message();
  }
  if (!s.ok() || database_away) {
    job->stop.store(true);
    if (window) window->Stop();
  }
  Notify(job_id);
}

void JobManager::Finished(const std::shared_ptr<RunningJob>& job, bool stopped) {
  std::string job_id;
  {
    MutexLock lock(&job->mu);
    job_id = job->job.job_id();
    if (!job->paused && !job->cancelled) {
      if (!job->error.empty()) {
        EndJob(&job->job, v1::JOB_STATE_FAILED);
        job->job.set_error(job->error);
      } else if (!stopped) {
        job->job.set_state(v1::JOB_STATE_SUCCEEDED);
        *job->job.mutable_progress() = job->clock.Make(job->done);
        job->job.set_finished_unix_s(UnixNow());
      }
      if (IsTerminal(job->job.state())) {
        if (Status s = store_->UpdateJob(job->job); !s.ok()) {
          Log(LogLevel::kError, "job state not stored",
              {{"job_id", job_id}, {"error", s.message()}});
        }
        Log(LogLevel::kInfo, "job finished",
            {{"job_id", job_id}, {"state", v1::JobState_Name(job->job.state())}});
      }
    }
  }
  bool resume = false;
  {
    MutexLock lock(&job->mu);
    resume = job->database_away;
  }
  {
    MutexLock lock(&mu_);
    auto it = running_.find(job_id);
    if (it != running_.end() && it->second == job) running_.erase(it);
    retention_due_ = true;
  }
  if (resume) resume_wanted_.store(true);  // once the store answers again
  housekeeping_cv_.NotifyAll();
  {
    MutexLock lock(&job->mu);
    job->window.reset();  // breaks the job <-> window reference cycle
  }
  Notify(job_id);
}

grpc::Status JobManager::Cancel(const std::string& job_id, v1::Job* out) {
  std::shared_ptr<RunningJob> running;
  {
    MutexLock lock(&mu_);
    auto it = running_.find(job_id);
    if (it != running_.end()) running = it->second;
  }
  if (running) {
    std::shared_ptr<TaskWindow> window;
    {
      MutexLock lock(&running->mu);
      if (!IsTerminal(running->job.state())) {
        running->cancelled = true;
        EndJob(&running->job, v1::JOB_STATE_CANCELLED);
        if (Status s = store_->UpdateJob(running->job); !s.ok()) return FromStore(s);
      }
      running->stop.store(true);
      window = running->window;
      *out = running->job;
    }
    if (window) window->Stop();
    Notify(job_id);
    return grpc::Status::OK;
  }
  Result<std::optional<StoredJob>> stored = store_->GetJob(job_id);
  if (!stored.ok()) return FromStore(stored.status());
  if (!stored->has_value())
    return grpc::Status(grpc::StatusCode::NOT_FOUND, "job_id: no job " + Excerpt(job_id));
  v1::Job job = (*stored)->job;
  if (!IsTerminal(job.state())) {
    EndJob(&job, v1::JOB_STATE_CANCELLED);
    if (Status s = store_->UpdateJob(job); !s.ok()) return FromStore(s);
    Notify(job_id);
  }
  *out = job;
  return grpc::Status::OK;
}

Status JobManager::ResumeUnfinished() {
  Result<std::vector<StoredJob>> jobs = store_->UnfinishedJobs();
  if (!jobs.ok()) {
    resume_wanted_.store(true);
    return jobs.status();
  }
  for (const StoredJob& job : *jobs) {
    if (IsRunning(job.job.job_id())) continue;
    Log(LogLevel::kInfo, "job resumed",
        {{"job_id", job.job.job_id()},
         {"done", std::to_string(job.job.progress().done())},
         {"total", std::to_string(job.job.progress().total())}});
    if (Status s = Start(job); !s.ok()) {
      resume_wanted_.store(true);
      return s;
    }
  }
  return Status::Ok();
}

Status JobManager::ResumeIfWanted() {
  if (!resume_wanted_.exchange(false)) return Status::Ok();
  return ResumeUnfinished();
}

void JobManager::Pause() {
  std::map<std::string, std::shared_ptr<RunningJob>> running;
  {
    MutexLock lock(&mu_);
    paused_ = true;
    running = running_;
  }
  housekeeping_cv_.NotifyAll();
  {
    MutexLock lock(&housekeeper_mu_);
    if (housekeeper_.joinable()) housekeeper_.join();
  }
  for (auto& [id, job] : running) {
    std::shared_ptr<TaskWindow> window;
    {
      MutexLock lock(&job->mu);
      job->paused = true;
      job->stop.store(true);
      window = job->window;
    }
    if (window) window->Stop();
  }
  std::vector<Wake> wakes;
  {
    MutexLock lock(&mu_);
    for (const auto& [token, w] : watchers_) wakes.push_back(w.wake);
  }
  for (const Wake& wake : wakes) wake();
}

bool JobManager::paused() const {
  MutexLock lock(&mu_);
  return paused_;
}

size_t JobManager::running() const {
  MutexLock lock(&mu_);
  return running_.size();
}

void JobManager::Subscribe(const std::string& job_id, Wake wake, uint64_t* token) {
  MutexLock lock(&mu_);
  *token = next_token_++;
  watchers_[*token] = Watcher{job_id, std::move(wake)};
}

void JobManager::Unsubscribe(uint64_t token) {
  MutexLock lock(&mu_);
  watchers_.erase(token);
}

void JobManager::Notify(const std::string& job_id) {
  std::vector<Wake> wakes;
  {
    MutexLock lock(&mu_);
    for (const auto& [token, w] : watchers_) {
      if (w.job_id == job_id) wakes.push_back(w.wake);
    }
  }
  for (const Wake& wake : wakes) wake();
}

}  // namespace swingplate::service
