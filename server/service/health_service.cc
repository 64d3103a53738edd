#include "service/health_service.h"

#include <optional>
#include <utility>
#include <vector>

#include "service/call_guard.h"
#include "text/excerpt.h"

namespace swingplate::service {

using grpc::health::v1::HealthCheckRequest;
using grpc::health::v1::HealthCheckResponse;

// One Watch stream. Its lifetime: created by Watch(), deleted in OnDone(),
// which gRPC calls only after Finish(); Finish() is called exactly once, by
// whoever set finished_ under mu_. A decided write (writing_ = true) keeps
// the stream alive until OnWriteDone, so actions may be taken after every
// lock is released.
class HealthWatcher final : public grpc::ServerWriteReactor<HealthCheckResponse> {
 public:
  enum class Action { kNone, kWrite, kFinish };

  HealthWatcher(HealthService* owner, std::string service)
      : owner_(owner), service_(std::move(service)) {}

  const std::string& service() const { return service_; }

  // Only the latest unsent status is kept: a watcher wants the current state.
  Action DecideSend(HealthService::ServingStatus status) EXCLUDES(mu_) {
    MutexLock lock(&mu_);
    pending_ = status;
    return writing_ ? Action::kNone : NextLocked();
  }

  Action DecideEnd() EXCLUDES(mu_) {
    MutexLock lock(&mu_);
    end_ = true;
    return writing_ ? Action::kNone : NextLocked();
  }

  void Act(Action action) {
    if (action == Action::kWrite) StartWrite(&response_);
    if (action == Action::kFinish) {
      Finish(grpc::Status(grpc::StatusCode::UNAVAILABLE, "the server is shutting down"));
    }
  }

  void OnWriteDone(bool ok) override EXCLUDES(mu_) {
    Action action = Action::kNone;
    {
      MutexLock lock(&mu_);
      writing_ = false;
      if (!ok) end_ = true;
      action = NextLocked();
    }
    Act(action);
  }

  void OnCancel() override { Act(DecideEnd()); }

  void OnDone() override {
    owner_->Unregister(this);
    delete this;
  }

 private:
  Action NextLocked() REQUIRES(mu_) {
    if (finished_) return Action::kNone;
    if (end_) {
      finished_ = true;
      return Action::kFinish;
    }
    if (!pending_) return Action::kNone;
    response_.set_status(*pending_);
    pending_.reset();
    writing_ = true;
    return Action::kWrite;
  }

  HealthService* const owner_;
  const std::string service_;
  Mutex mu_;
  std::optional<HealthService::ServingStatus> pending_ GUARDED_BY(mu_);
  bool writing_ GUARDED_BY(mu_) = false;
  bool end_ GUARDED_BY(mu_) = false;
  bool finished_ GUARDED_BY(mu_) = false;
  // Set under mu_ by NextLocked, then read by the one write it started.
  HealthCheckResponse response_;
};

namespace {

using Decisions = std::vector<std::pair<HealthWatcher*, HealthWatcher::Action>>;

void ActOn(const Decisions& decisions) {
  for (const auto& [watcher, action] : decisions) watcher->Act(action);
}

}  // namespace

HealthService::ServingStatus HealthService::StatusLocked(std::string_view service) const {
  auto it = statuses_.find(service);
  return it == statuses_.end() ? HealthCheckResponse::SERVICE_UNKNOWN : it->second;
}

HealthService::ServingStatus HealthService::Status(std::string_view service) const {
  MutexLock lock(&mu_);
  return StatusLocked(service);
}

void HealthService::SetServing(std::string_view service, bool serving) {
  Decisions decisions;
  {
    MutexLock lock(&mu_);
    if (shut_down_) return;
    const ServingStatus status =
        serving ? HealthCheckResponse::SERVING : HealthCheckResponse::NOT_SERVING;
    auto [it, added] = statuses_.try_emplace(std::string(service), status);
    if (!added && it->second == status) return;
    it->second = status;
    for (HealthWatcher* w : watchers_) {
      if (w->service() == service) decisions.emplace_back(w, w->DecideSend(status));
    }
  }
  ActOn(decisions);
}

void HealthService::SetAllServing(bool serving) {
  std::vector<std::string> names;
  {
    MutexLock lock(&mu_);
    for (const auto& [name, status] : statuses_) names.push_back(name);
  }
  for (const std::string& name : names) SetServing(name, serving);
}

void HealthService::Shutdown() {
  SetAllServing(false);
  MutexLock lock(&mu_);
  shut_down_ = true;
}

void HealthService::EndWatches() {
  Decisions decisions;
  {
    MutexLock lock(&mu_);
    watches_ended_ = true;
    for (HealthWatcher* w : watchers_) decisions.emplace_back(w, w->DecideEnd());
  }
  ActOn(decisions);
}

void HealthService::Unregister(HealthWatcher* watcher) {
  MutexLock lock(&mu_);
  watchers_.erase(watcher);
}

grpc::ServerUnaryReactor* HealthService::Check(grpc::CallbackServerContext* context,
                                               const HealthCheckRequest* request,
                                               HealthCheckResponse* response) {
  // Not in the call log (probes would flood it); failures are logged by Guard.
  grpc::ServerUnaryReactor* reactor = context->DefaultReactor();
  reactor->Finish(Guard("Health.Check", [&] {
    const ServingStatus status = Status(request->service());
    if (status == HealthCheckResponse::SERVICE_UNKNOWN) {
      return grpc::Status(grpc::StatusCode::NOT_FOUND,
                          "unknown service " + Excerpt(request->service()));
    }
    response->set_status(status);
    return grpc::Status::OK;
  }));
  return reactor;
}

grpc::ServerWriteReactor<HealthCheckResponse>* HealthService::Watch(
    grpc::CallbackServerContext* /*context*/, const HealthCheckRequest* request) {
  return GuardStreamStart<HealthCheckResponse>("Health.Watch", [&] {
    auto* watcher = new HealthWatcher(this, request->service());
    HealthWatcher::Action action = HealthWatcher::Action::kNone;
    {
      MutexLock lock(&mu_);
      watchers_.insert(watcher);
      action = watches_ended_ ? watcher->DecideEnd()
                              : watcher->DecideSend(StatusLocked(request->service()));
    }
    watcher->Act(action);
    return watcher;
  });
}

}  // namespace swingplate::service
