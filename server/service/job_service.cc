#include "service/job_service.h"

#include <atomic>
#include <memory>
#include <string>
#include <utility>

#include "service/authenticator.h"
#include "service/call_guard.h"
#include "service/call_log.h"
#include "service/rpc_errors.h"
#include "service/stream_outlet.h"
#include "service/stream_slots.h"
#include "text/excerpt.h"

namespace swingplate::service {
namespace {

constexpr uint32_t kDefaultListPageSize = 50, kMaxListPageSize = 1000;
constexpr uint32_t kDefaultResultsPageSize = 1000, kMaxResultsPageSize = 10000;
// Room left in a results page for everything but the results themselves.
constexpr uint64_t kPageOverheadBytes = 64 << 10;
// Results a watch reads from the store at a time.
constexpr size_t kWatchReadAhead = 64;

grpc::Status NotFound(const std::string& job_id) {
  return grpc::Status(grpc::StatusCode::NOT_FOUND, "job_id: no job " + Excerpt(job_id));
}

// Reads the job or answers NOT_FOUND / the store's error. Someone else's job
// is NOT_FOUND too: a job id tells nothing about other principals' jobs.
grpc::Status LoadJob(JobStore* store, const std::string& job_id, const Principal& caller,
                     v1::Job* job) {
  Result<std::optional<StoredJob>> stored = store->GetJob(job_id);
  if (!stored.ok()) return ToGrpcStatus(stored.status(), "");
  if (!stored->has_value() || !MayAccess(caller, (*stored)->owner)) return NotFound(job_id);
  *job = (*stored)->job;
  return grpc::Status::OK;
}

using WatchOutlet = StreamOutlet<v1::JobUpdate>;

class WatchCall : public std::enable_shared_from_this<WatchCall> {
 public:
  WatchCall(JobManager* manager, const ServiceEnvironment* env, Principal caller,
            std::string job_id, uint64_t from, std::shared_ptr<WatchOutlet> outlet)
      : manager_(manager),
        env_(env),
        caller_(std::move(caller)),
        job_id_(std::move(job_id)),
        next_(from),
        outlet_(std::move(outlet)) {}

  // The subscription keeps the call alive while it waits for the job; Close()
  // ends it. A cancelled call is woken to close itself.
  void Start() {
    auto self = shared_from_this();
    manager_->Subscribe(
        job_id_, [self] { self->Wake(); }, &token_);
    outlet_->OnCancelled([self] { self->Wake(); });
    Wake();
  }

 private:
  void Wake() {
    if (pending_.fetch_add(1) != 0) return;  // a run is scheduled or running
    auto self = shared_from_this();
    if (!env_->control->Submit([self] { self->Run(); })) {
      Close(grpc::Status(grpc::StatusCode::UNAVAILABLE, "server is shutting down"));
    }
  }

  // Produces until no wake arrived during the last round.
  void Run() {
    for (;;) {
      pending_.store(1);
      if (grpc::Status s = Guard("WatchJob", [this] { Produce(); }); !s.ok()) Close(std::move(s));
      if (pending_.fetch_sub(1) == 1) return;
    }
  }

  void Produce() {
    if (closed_) return;
    if (outlet_->cancelled())
      return Close(grpc::Status(grpc::StatusCode::CANCELLED, "call cancelled"));
    v1::Job job;
    if (grpc::Status s = LoadJob(manager_->store(), job_id_, caller_, &job); !s.ok())
      return Close(s);
    if (!sent_first_) {
      v1::JobUpdate first;
      *first.mutable_job() = job;
      outlet_->Push(std::move(first), /*force=*/true);
      sent_first_ = true;
    }
    for (;;) {
      const size_t room = outlet_->capacity() - std::min(outlet_->capacity(), outlet_->queued());
      if (room == 0) {
        if (outlet_->ParkUntilSpace([self = shared_from_this()] { self->Wake(); })) return;
        if (outlet_->cancelled())
          return Close(grpc::Status(grpc::StatusCode::CANCELLED, "call cancelled"));
        continue;
      }
      const size_t want = std::min(room, kWatchReadAhead);
      Result<std::vector<StoredResult>> results =
          manager_->store()->ResultsByArrival(job_id_, next_, want);
      if (!results.ok()) return Close(ToGrpcStatus(results.status(), ""));
      for (StoredResult& r : *results) {
        v1::JobUpdate update;
        *update.mutable_job() = job;
        *update.mutable_result() = std::move(r.result);
        update.set_result_index(r.arrival);
        next_ = r.arrival + 1;
        outlet_->Push(std::move(update), /*force=*/true);
      }
      if (results->size() < want) break;  // caught up
    }
    if (IsTerminal(job.state())) {
      v1::JobUpdate last;
      *last.mutable_job() = job;
      outlet_->Push(std::move(last), /*force=*/true);
      Close(grpc::Status::OK);
    } else if (manager_->paused()) {
      Close(
          grpc::Status(grpc::StatusCode::UNAVAILABLE,
                       "server is draining; watch again with from_index " + std::to_string(next_)));
    }
    // Otherwise the job manager wakes us after its next result or state change.
  }

  void Close(grpc::Status status) {
    closed_ = true;
    manager_->Unsubscribe(token_);
    outlet_->Close(std::move(status));
  }

  JobManager* manager_;
  const ServiceEnvironment* env_;
  const Principal caller_;
  const std::string job_id_;
  uint64_t next_;  // next arrival index to send
  std::shared_ptr<WatchOutlet> outlet_;
  uint64_t token_ = 0;
  std::atomic<int> pending_{0};
  bool sent_first_ = false;
  std::atomic<bool> closed_{false};
};

}  // namespace

grpc::ServerUnaryReactor* JobServiceImpl::SubmitJob(grpc::CallbackServerContext* context,
                                                    const v1::SubmitJobRequest* request,
                                                    v1::Job* response) {
  return GuardUnaryStart(context, "SubmitJob", [&] {
    Principal caller;
    if (grpc::Status s = env_->auth->Authenticate(*context, &caller); !s.ok()) {
      return FinishUnary(context, "SubmitJob", [&] { return s; });
    }
    grpc::ServerUnaryReactor* reactor = context->DefaultReactor();
    auto record = std::make_shared<CallRecord>("SubmitJob", 0);
    JobManager* manager = manager_;
    const bool queued =
        env_->control->Submit([manager, request, response, reactor, record, owner = caller.name] {
          grpc::Status s =
              Guard("SubmitJob", [&] { return manager->Submit(*request, owner, response); });
          record->set_scenarios(response->progress().total());
          record->Done(s);
          reactor->Finish(s);
        });
    if (!queued) {
      grpc::Status s(grpc::StatusCode::UNAVAILABLE, "server is shutting down");
      record->Done(s);
      reactor->Finish(s);
    }
    return reactor;
  });
}

grpc::ServerUnaryReactor* JobServiceImpl::GetJob(grpc::CallbackServerContext* context,
                                                 const v1::GetJobRequest* request,
                                                 v1::Job* response) {
  return FinishUnary(context, "GetJob", [&] {
    Principal caller;
    if (grpc::Status s = env_->auth->Authenticate(*context, &caller); !s.ok()) return s;
    return LoadJob(manager_->store(), request->job_id(), caller, response);
  });
}

grpc::ServerWriteReactor<v1::JobUpdate>* JobServiceImpl::WatchJob(
    grpc::CallbackServerContext* context, const v1::WatchJobRequest* request) {
  return GuardStreamStart<v1::JobUpdate>("WatchJob", [&] {
    Principal caller;
    if (grpc::Status s = env_->auth->Authenticate(*context, &caller); !s.ok()) {
      return RefusedStream<v1::JobUpdate>("WatchJob", std::move(s));
    }
    OpenedStream<WatchOutlet> opened =
        OpenStream<WatchOutlet>(*env_, std::make_shared<CallRecord>("WatchJob", 0));
    WatchOutlet::Endpoints& ends = opened.ends;
    if (!opened.admitted) return ends.reactor;
    grpc::Status s = Guard("WatchJob", [&] {
      auto call = std::make_shared<WatchCall>(manager_, env_, std::move(caller), request->job_id(),
                                              request->from_index(), ends.outlet);
      call->Start();
    });
    if (!s.ok()) ends.outlet->Close(std::move(s));
    return ends.reactor;
  });
}

grpc::ServerUnaryReactor* JobServiceImpl::CancelJob(grpc::CallbackServerContext* context,
                                                    const v1::CancelJobRequest* request,
                                                    v1::Job* response) {
  return FinishUnary(context, "CancelJob", [&] {
    Principal caller;
    if (grpc::Status s = env_->auth->Authenticate(*context, &caller); !s.ok()) return s;
    // The owner never changes, so checking it before the cancel is enough.
    if (grpc::Status s = LoadJob(manager_->store(), request->job_id(), caller, response); !s.ok())
      return s;
    return manager_->Cancel(request->job_id(), response);
  });
}

grpc::ServerUnaryReactor* JobServiceImpl::ListJobs(grpc::CallbackServerContext* context,
                                                   const v1::ListJobsRequest* request,
                                                   v1::ListJobsResponse* response) {
  return FinishUnary(context, "ListJobs", [&] {
    Principal caller;
    if (grpc::Status s = env_->auth->Authenticate(*context, &caller); !s.ok()) return s;
    const uint32_t page_size =
        request->page_size() == 0 ? kDefaultListPageSize : request->page_size();
    if (page_size > kMaxListPageSize) return InvalidArgument("page_size", "must be <= 1000");
    if (!v1::JobState_IsValid(request->state())) {
      return InvalidArgument("state", "unknown JobState value " + std::to_string(request->state()) +
                                          " (0 = any state)");
    }
    Result<JobPage> page = manager_->store()->ListJobs(
        request->state(), page_size, request->page_token(),
        caller.admin ? std::nullopt : std::optional<std::string_view>(caller.name));
    if (!page.ok()) return ToGrpcStatus(page.status(), "");
    for (v1::Job& job : page->jobs) *response->add_jobs() = std::move(job);
    response->set_next_page_token(page->next_page_token);
    return grpc::Status::OK;
  });
}

grpc::ServerUnaryReactor* JobServiceImpl::GetJobResults(grpc::CallbackServerContext* context,
                                                        const v1::GetJobResultsRequest* request,
                                                        v1::GetJobResultsResponse* response) {
  return FinishUnary(context, "GetJobResults", [&] {
    Principal caller;
    if (grpc::Status s = env_->auth->Authenticate(*context, &caller); !s.ok()) return s;
    const uint32_t page_size =
        request->page_size() == 0 ? kDefaultResultsPageSize : request->page_size();
    if (page_size > kMaxResultsPageSize) return InvalidArgument("page_size", "must be <= 10000");
    if (grpc::Status s =
            LoadJob(manager_->store(), request->job_id(), caller, response->mutable_job());
        !s.ok()) {
      return s;
    }
    const uint64_t max_bytes = env_->limits.max_message_bytes > 2 * kPageOverheadBytes
                                   ? env_->limits.max_message_bytes - kPageOverheadBytes
                                   : env_->limits.max_message_bytes / 2;
    uint64_t next = 0;
    Result<std::vector<v1::PointResult>> results = manager_->store()->ResultsByIndex(
        request->job_id(), request->start_index(), page_size, max_bytes, &next);
    if (!results.ok()) return ToGrpcStatus(results.status(), "");
    for (v1::PointResult& r : *results) *response->add_results() = std::move(r);
    response->set_next_index(next);
    return grpc::Status::OK;
  });
}

}  // namespace swingplate::service
