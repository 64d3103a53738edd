// TaskWindow: runs the items of one call (Evaluate runs, sweep points, job
// points) on the shared WorkerPool with at most `window` of them queued or
// running at a time. A finished item launches the next, so concurrent calls
// interleave in the pool's FIFO instead of one call flooding it, and a
// streaming call can hold launches back (the gate) while its reader is slow.
//
// Thread safety: all methods may be called from any thread; `run` is called on
// workers, concurrently for different items; `done` is called exactly once,
// from the thread that finished the last item (or from Stop()/Pump() when
// nothing is in flight).
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "service/worker_pool.h"
#include "sync/mutex.h"

namespace swingplate::service {

class TaskWindow : public std::enable_shared_from_this<TaskWindow> {
 public:
  using Run = std::function<void(uint64_t item)>;
  using Gate = std::function<bool()>;  // may another item start now?
  using Done = std::function<void(bool stopped)>;

  static std::shared_ptr<TaskWindow> Create(WorkerPool* pool, std::vector<uint64_t> items,
                                            unsigned window, Run run, Done done,
                                            Gate gate = nullptr);

  // Launches items while the window and the gate allow. Call once to start and
  // again whenever the gate may have opened.
  void Pump() EXCLUDES(mu_);
  // No further launches; `done(true)` follows once the running items return.
  void Stop() EXCLUDES(mu_);

  uint64_t finished() const EXCLUDES(mu_);
  uint64_t total() const { return items_.size(); }

 private:
  TaskWindow(WorkerPool* pool, std::vector<uint64_t> items, unsigned window, Run run, Done done,
             Gate gate);
  void Finished() EXCLUDES(mu_);
  // Another item may be launched (not stopped, items left, window not full).
  bool HasRoom() const EXCLUDES(mu_);
  bool HasRoomLocked() const REQUIRES(mu_);
  // True when `done` must be called now (and marks it called).
  bool TakeDoneLocked() REQUIRES(mu_);

  WorkerPool* pool_;
  const std::vector<uint64_t> items_;
  const unsigned window_;
  const Run run_;
  const Done done_;
  const Gate gate_;

  mutable Mutex mu_;
  size_t next_ GUARDED_BY(mu_) = 0;
  unsigned in_flight_ GUARDED_BY(mu_) = 0;
  uint64_t finished_ GUARDED_BY(mu_) = 0;
  bool stopped_ GUARDED_BY(mu_) = false;
  bool done_called_ GUARDED_BY(mu_) = false;
};

}  // namespace swingplate::service
