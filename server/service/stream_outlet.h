// StreamOutlet: a server-streaming call's bounded outbox. A producer (a task
// on the worker pool) pushes responses; the call's ServerWriteReactor (gRPC's
// callback API, as in gRPC's route_guide callback example) writes them one at
// a time: exactly one write in flight, the next message started when the
// previous write completes. The queue holds at most `capacity` messages
// (forced pushes may add a small, producer-bounded number more), so a reader
// that stops reading makes the producer wait or park, never the server buffer
// without bound.
//
// Parking: a producer that finds the queue full calls ParkUntilSpace(resume)
// and returns its worker to the pool; `resume` runs once the reader has drained
// the queue to half its capacity, or the call was cancelled (the producer then
// sees cancelled() and calls Close()).
//
// Writes started by a producer's Push (the queue was empty and no write in
// flight) are handed to the `writer` pool, so that serialization and the
// socket syscalls do not run on the solver's worker; writes chained from
// OnWriteDone() start on the gRPC thread that completed the previous one.
//
// Failures: nothing the outlet runs may throw on a gRPC thread. A message
// whose `prepare` fails (no memory) ends the stream with that status (Guard,
// call_guard.h) and cancels the producer; hooks that throw are logged.
//
// Lifetime: Create() returns the reactor for the handler to hand to gRPC and
// a shared_ptr the producer keeps. The reactor deletes itself in OnDone(); the
// outlet never touches it after Finish() (the decision to write or finish is
// taken under one mutex, so a write is never started after Finish). OnDone()
// also drops the resume and cancel hooks, which usually hold the producer:
// the producer and its outlet die with their last outside reference
// (StreamGauges::live_outlets counts the outlets alive).
//
// Thread safety: every public method may be called from any thread.
#pragma once

#include <grpcpp/grpcpp.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstddef>
#include <deque>
#include <functional>
#include <memory>
#include <optional>
#include <utility>

#include "service/call_guard.h"
#include "service/stream_gauges.h"
#include "service/worker_pool.h"
#include "sync/mutex.h"

namespace swingplate::service {

template <typename Response>
class StreamOutlet {
 public:
  using Reactor = grpc::ServerWriteReactor<Response>;
  // Called from the reactor's OnDone with the status the call finished with.
  using DoneCallback = std::function<void(const grpc::Status&)>;

  struct Endpoints {
    Reactor* reactor;                      // return this from the handler
    std::shared_ptr<StreamOutlet> outlet;  // the producer's side
  };

  // `writer` may be null (writes then start on the producer's thread).
  static Endpoints Create(size_t capacity, WorkerPool* writer, DoneCallback on_done) {
    std::shared_ptr<StreamOutlet> outlet(new StreamOutlet(capacity, writer, std::move(on_done)));
    auto* reactor = new OutletReactor(outlet);
    outlet->reactor_ = reactor;
    return {reactor, outlet};
  }
  ~StreamOutlet() { StreamGauges::live_outlets.fetch_sub(1, std::memory_order_relaxed); }

  // Queues `message` (moved from only when accepted). Without `force` it is
  // refused (false) when the queue is full; it is always refused after
  // cancellation or Close(). A write it starts goes to the writer pool unless
  // `defer_write` is false (a producer with nothing left to compute).
  bool Push(Response&& message, bool force = false, bool defer_write = true) EXCLUDES(mu_) {
    Action action;
    {
      MutexLock lock(&mu_);
      if (cancelled_ || closing_) return false;
      if (!force && queue_.size() >= capacity_) return false;
      Count(message, +1);
      queue_.push_back(std::move(message));
      high_water_ = std::max(high_water_, queue_.size());
      action = AdvanceLocked();
    }
    Perform(std::move(action), defer_write);
    return true;
  }

  // `prepare` runs on each message just before it is written, on the thread
  // that writes it (the writer pool or a gRPC thread, never the producer's
  // except for its forced tail): the place for work that should stay off the
  // producer. Set it before the first Push.
  void SetPrepare(std::function<void(Response*)> prepare) { prepare_ = std::move(prepare); }

  // Blocks up to `timeout` for room in the queue; false on timeout or cancel.
  bool WaitForSpace(std::chrono::milliseconds timeout) EXCLUDES(mu_) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    MutexLock lock(&mu_);
    while (!cancelled_ && queue_.size() >= capacity_) {
      if (!cv_.WaitUntil(&mu_, deadline)) break;
    }
    return !cancelled_ && queue_.size() < capacity_;
  }

  // Returns false (nothing stored) when there is room or the call is cancelled
  // or done: the caller continues at once. Otherwise stores `resume`, to be run once
  // (from a gRPC thread; it must only schedule work) when the queue is half
  // empty or the call is cancelled, and returns true.
  bool ParkUntilSpace(std::function<void()> resume) EXCLUDES(mu_) {
    MutexLock lock(&mu_);
    if (cancelled_ || done_ || queue_.size() < capacity_) return false;
    resume_ = std::move(resume);
    StreamGauges::parks.fetch_add(1, std::memory_order_relaxed);
    return true;
  }

  // Runs `hook` once (from a gRPC thread; it must only schedule work) when the
  // call is cancelled, or at once if it already is: for producers that sleep
  // without parking (a job watch waiting for results).
  void OnCancelled(std::function<void()> hook) EXCLUDES(mu_) {
    {
      MutexLock lock(&mu_);
      if (done_) return;  // finished without a cancel: the hook would never run
      if (!cancelled_) {
        cancel_hook_ = std::move(hook);
        return;
      }
    }
    hook();
  }

  // Ends the stream with `status` once the queued messages are written (at
  // once if the call is cancelled). Later calls are ignored.
  void Close(grpc::Status status) EXCLUDES(mu_) {
    Action action;
    {
      MutexLock lock(&mu_);
      if (closing_) return;
      closing_ = true;
      final_status_ = std::move(status);
      action = AdvanceLocked();
    }
    Perform(std::move(action));
  }

  bool cancelled() const { return cancel_flag_.load(); }
  // Set once the call is cancelled (client cancel, deadline, broken stream,
  // server shutdown); cheap enough to poll once per solver step.
  const std::atomic<bool>* cancel_flag() const { return &cancel_flag_; }
  bool closed() const EXCLUDES(mu_) {
    MutexLock lock(&mu_);
    return closing_;
  }
  size_t queued() const EXCLUDES(mu_) {
    MutexLock lock(&mu_);
    return queue_.size();
  }
  // Largest queue length seen (tests check that it stays bounded).
  size_t high_water() const EXCLUDES(mu_) {
    MutexLock lock(&mu_);
    return high_water_;
  }
  size_t capacity() const { return capacity_; }

 private:
  class OutletReactor final : public Reactor {
   public:
    explicit OutletReactor(std::shared_ptr<StreamOutlet> outlet) : outlet_(std::move(outlet)) {}
    void OnWriteDone(bool ok) override { outlet_->OnWriteDone(ok); }
    void OnCancel() override { outlet_->OnCancel(); }
    void OnDone() override {
      outlet_->OnDone();
      delete this;
    }

   private:
    std::shared_ptr<StreamOutlet> outlet_;
  };

  // What to do outside the lock after a state change.
  struct Action {
    Response* write = nullptr;
    std::optional<grpc::Status> finish;
    std::function<void()> resume;
    std::function<void()> cancel_hook;
  };

  StreamOutlet(size_t capacity, WorkerPool* writer, DoneCallback on_done)
      : capacity_(std::max<size_t>(1, capacity)), writer_(writer), on_done_(std::move(on_done)) {
    StreamGauges::live_outlets.fetch_add(1, std::memory_order_relaxed);
  }

  // Decides the next step; only one of "write" and "finish" can be chosen, and
  // never while a write is in flight.
  Action AdvanceLocked() REQUIRES(mu_) {
    Action action;
    if (cancelled_) {
      for (const Response& m : queue_) Count(m, -1);
      queue_.clear();
      if (resume_) action.resume = std::exchange(resume_, nullptr);
      if (cancel_hook_) action.cancel_hook = std::exchange(cancel_hook_, nullptr);
    } else if (resume_ && queue_.size() <= capacity_ / 2) {
      action.resume = std::exchange(resume_, nullptr);
    }
    if (finished_ || write_in_flight_) return action;
    if (!queue_.empty()) {
      Count(queue_.front(), -1);
      in_flight_ = std::move(queue_.front());
      queue_.pop_front();
      write_in_flight_ = true;
      action.write = &in_flight_;
      cv_.NotifyAll();
    } else if (closing_) {
      finished_ = true;
      action.finish = cancelled_ && final_status_.ok()
                          ? grpc::Status(grpc::StatusCode::CANCELLED, "call cancelled")
                          : final_status_;
    }
    return action;
  }

  static void Count(const Response& message, int sign) {
    StreamGauges::queued_messages.fetch_add(sign, std::memory_order_relaxed);
    StreamGauges::queued_bytes.fetch_add(sign * static_cast<int64_t>(message.ByteSizeLong()),
                                         std::memory_order_relaxed);
  }

  // Runs on producers and on gRPC threads: nothing here may throw (Guard), or
  // a gRPC thread would abort the server and a producer's stream would hang
  // with a write marked in flight that never started.
  void Perform(Action action, bool defer_write = false) EXCLUDES(mu_) {
    if (action.write != nullptr) {
      // The reactor stays alive: no Finish() until this write's OnWriteDone().
      // The outlet outlives the write (the reactor owns it until OnDone).
      Reactor* reactor = reactor_;
      Response* message = action.write;
      auto write = [this, reactor, message] {
        grpc::Status prepared = Guard("stream write", [&] {
          if (prepare_) prepare_(message);
        });
        if (!prepared.ok()) return AbandonWrite(std::move(prepared));
        reactor->StartWrite(message);
      };
      bool deferred = false;
      if (defer_write && writer_ != nullptr) {
        (void)Guard("stream write", [&] { deferred = writer_->Submit(write); });
      }
      if (!deferred) write();
    }
    if (action.finish) reactor_->Finish(*action.finish);
    if (action.resume) (void)Guard("stream resume", action.resume);
    if (action.cancel_hook) (void)Guard("stream cancel hook", action.cancel_hook);
  }

  // The message chosen for writing could not be prepared (no memory): the
  // stream ends with `status` and the producer sees the call as cancelled.
  void AbandonWrite(grpc::Status status) EXCLUDES(mu_) {
    Action action;
    {
      MutexLock lock(&mu_);
      write_in_flight_ = false;
      if (!closing_ || final_status_.ok()) final_status_ = std::move(status);
      closing_ = true;
      cancelled_ = true;
      cancel_flag_.store(true);
      action = AdvanceLocked();
      cv_.NotifyAll();
    }
    Perform(std::move(action));
  }

  // A failed write means the stream is broken: the client went away.
  void OnWriteDone(bool ok) { Transition(/*write_done=*/true, /*cancel=*/!ok); }
  void OnCancel() { Transition(/*write_done=*/false, /*cancel=*/true); }

  void Transition(bool write_done, bool cancel) EXCLUDES(mu_) {
    Action action;
    {
      MutexLock lock(&mu_);
      if (write_done) write_in_flight_ = false;
      if (cancel) {
        cancelled_ = true;
        cancel_flag_.store(true);
      }
      action = AdvanceLocked();
      cv_.NotifyAll();
    }
    Perform(std::move(action));
  }

  void OnDone() EXCLUDES(mu_) {
    grpc::Status status;
    std::function<void()> resume, cancel_hook;  // destroyed outside the lock
    {
      MutexLock lock(&mu_);
      done_ = true;
      status = cancelled_ && final_status_.ok()
                   ? grpc::Status(grpc::StatusCode::CANCELLED, "call cancelled")
                   : final_status_;
      // Nothing is cancelled or resumed after the call is done. The hooks
      // capture their producer, which holds this outlet: dropping them breaks
      // that cycle (a WatchJob that ended without a cancel leaked its call).
      resume = std::exchange(resume_, nullptr);
      cancel_hook = std::exchange(cancel_hook_, nullptr);
    }
    if (on_done_) (void)Guard("stream done", [&] { on_done_(status); });
  }

  const size_t capacity_;
  WorkerPool* const writer_;
  DoneCallback on_done_;
  Reactor* reactor_ = nullptr;

  mutable Mutex mu_;
  CondVar cv_;  // the queue shrank, or the call was cancelled
  std::deque<Response> queue_ GUARDED_BY(mu_);
  // The message being written: chosen under mu_, then read by the one write
  // in flight outside it (no other write starts before its OnWriteDone).
  Response in_flight_;
  size_t high_water_ GUARDED_BY(mu_) = 0;
  bool write_in_flight_ GUARDED_BY(mu_) = false;
  bool closing_ GUARDED_BY(mu_) = false;
  bool finished_ GUARDED_BY(mu_) = false;
  bool done_ GUARDED_BY(mu_) = false;  // OnDone ran: the reactor is gone
  bool cancelled_ GUARDED_BY(mu_) = false;
  std::atomic<bool> cancel_flag_{false};
  grpc::Status final_status_ GUARDED_BY(mu_);
  std::function<void()> resume_ GUARDED_BY(mu_);
  std::function<void()> cancel_hook_ GUARDED_BY(mu_);
  std::function<void(Response*)> prepare_;  // set before the first Push
};

}  // namespace swingplate::service
