#include "service/sweep_stream.h"

#include <atomic>
#include <memory>
#include <mutex>
#include <numeric>
#include <string>
#include <utility>
#include <vector>

#include "service/call_guard.h"
#include "service/call_log.h"
#include "service/point_runner.h"
#include "service/progress_clock.h"
#include "service/rpc_errors.h"
#include "service/stream_outlet.h"
#include "service/stream_slots.h"
#include "service/sweep_plan.h"
#include "service/task_window.h"
#include "sync/mutex.h"

namespace swingplate::service {
namespace {

using Outlet = StreamOutlet<v1::SweepResponse>;

class SweepCall : public std::enable_shared_from_this<SweepCall> {
 public:
  SweepCall(const ServiceEnvironment& env, SweepPlan plan, PointOptions options,
            std::shared_ptr<Outlet> outlet)
      : env_(env),
        plan_(std::move(plan)),
        options_(std::move(options)),
        outlet_(std::move(outlet)),
        clock_(plan_.size()) {}

  void Schedule() {
    auto self = shared_from_this();
    if (!env_.pool->Submit([self] {
          if (grpc::Status s = Guard("RunSweep", [&] { self->Prepare(); }); !s.ok()) {
            self->outlet_->Close(std::move(s));
          }
        })) {
      outlet_->Close(grpc::Status(grpc::StatusCode::UNAVAILABLE, "server is shutting down"));
    }
  }

 private:
  // On a worker: resolve every point, send the header, start the window.
  void Prepare() {
    if (grpc::Status s = plan_.ValidatePoints(env_.limits); !s.ok()) return outlet_->Close(s);
    if (outlet_->cancelled()) return outlet_->Close(grpc::Status::CANCELLED);
    v1::SweepResponse header;
    header.mutable_header()->set_total(plan_.size());
    header.mutable_header()->set_sweep_points(plan_.total());
    for (const std::string& f : plan_.fields()) header.mutable_header()->add_fields(f);
    *header.mutable_progress() = clock_.Make(0);
    outlet_->Push(std::move(header), /*force=*/true);

    std::vector<uint64_t> items(plan_.size());
    std::iota(items.begin(), items.end(), plan_.first());  // indices in the whole sweep
    auto self = shared_from_this();
    window_ = TaskWindow::Create(
        env_.pool, std::move(items), 2 * env_.pool->size(), [self](uint64_t i) { self->RunOne(i); },
        [self](bool) { self->Finish(); }, [self] { return self->MayStart(); });
    window_->Pump();
  }

  // The gate: another point may start while the outlet has room.
  bool MayStart() {
    if (!outlet_->cancelled() && outlet_->queued() < outlet_->capacity()) return true;
    std::weak_ptr<TaskWindow> weak = window_;
    if (!outlet_->cancelled() && outlet_->ParkUntilSpace([weak] {
          if (auto w = weak.lock()) w->Pump();
        })) {
      return false;
    }
    if (!outlet_->cancelled()) return true;
    window_->Stop();
    return false;
  }

  void RunOne(uint64_t index) {
    if (outlet_->cancelled()) return window_->Stop();
    v1::SweepResponse response;
    grpc::Status s = Guard("RunSweep point", [&] {
      return RunPoint(plan_, index, options_, outlet_->cancel_flag(), response.mutable_point());
    });
    if (s.ok() && options_.history) {
      const uint64_t total = samples_sent_.fetch_add(response.point().history().samples().count()) +
                             response.point().history().samples().count();
      if (total > env_.limits.max_samples_per_call) {
        s = ResourceExhausted("max_samples_per_call",
                              "the sweep's histories exceed " +
                                  std::to_string(env_.limits.max_samples_per_call) +
                                  " samples; set history.max_samples or sweep fewer points");
      }
    }
    if (!s.ok()) {
      {
        MutexLock lock(&mu_);
        if (error_.ok()) error_ = s;
      }
      return window_->Stop();
    }
    if (outlet_->cancelled() || response.point().summary().status() == v1::RUN_STATUS_CANCELLED) {
      return window_->Stop();
    }
    // Counted and queued under one lock, so that `done` rises by one with
    // every message even when two workers finish at once.
    MutexLock lock(&progress_mu_);
    *response.mutable_progress() = clock_.Make(done_.fetch_add(1) + 1);
    outlet_->Push(std::move(response), /*force=*/true);
  }

  void Finish() {
    grpc::Status status;
    {
      MutexLock lock(&mu_);
      status = error_;
    }
    if (status.ok() && (outlet_->cancelled() || done_.load() < plan_.size())) {
      status = grpc::Status(grpc::StatusCode::CANCELLED, "call cancelled");
    }
    outlet_->Close(status);
    window_.reset();  // breaks the call <-> window reference cycle
  }

  const ServiceEnvironment& env_;
  const SweepPlan plan_;
  const PointOptions options_;
  std::shared_ptr<Outlet> outlet_;
  const ProgressClock clock_;
  std::shared_ptr<TaskWindow> window_;
  std::atomic<uint64_t> done_{0};
  Mutex progress_mu_;  // orders the progress counts with the pushes
  std::atomic<uint64_t> samples_sent_{0};
  Mutex mu_;
  grpc::Status error_ GUARDED_BY(mu_);
};

}  // namespace

namespace {

// Everything after the outlet exists: the plan, the options, the call.
void BeginRunSweep(const v1::SweepRequest& request, const ServiceEnvironment& env,
                   const std::shared_ptr<Outlet>& outlet, CallRecord* record) {
  SweepPlan plan;
  const v1::PointRange* range = request.has_point_range() ? &request.point_range() : nullptr;
  if (grpc::Status s = SweepPlan::Build(request.sweep(), "sweep", env.limits, &plan, range);
      !s.ok()) {
    outlet->Close(s);
    return;
  }
  record->set_scenarios(plan.size());
  PointOptions options;
  options.limits = env.limits;
  options.history = WantsHistory(request.history());
  if (options.history) {
    Violations violations;
    options.layout = ParseHistoryOptions(request.history(), "history", &violations);
    if (!violations.empty()) {
      outlet->Close(violations.ToStatus());
      return;
    }
    if (grpc::Status s = CheckPointOptions(options); !s.ok()) {
      outlet->Close(s);
      return;
    }
  }
  auto call = std::make_shared<SweepCall>(env, std::move(plan), std::move(options), outlet);
  call->Schedule();
}

}  // namespace

grpc::ServerWriteReactor<v1::SweepResponse>* StartRunSweep(grpc::CallbackServerContext* /*context*/,
                                                           const v1::SweepRequest& request,
                                                           const ServiceEnvironment& env) {
  auto record = std::make_shared<CallRecord>("RunSweep", 0);
  OpenedStream<Outlet> opened = OpenStream<Outlet>(env, record);
  Outlet::Endpoints& ends = opened.ends;
  if (!opened.admitted) return ends.reactor;
  grpc::Status s =
      Guard("RunSweep", [&] { BeginRunSweep(request, env, ends.outlet, record.get()); });
  if (!s.ok()) ends.outlet->Close(std::move(s));
  return ends.reactor;
}

}  // namespace swingplate::service
