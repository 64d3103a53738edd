// WorkerPool: a fixed set of threads that runs every solve of every call
// (Simulate streams, Evaluate batches, sweep points, job points), so gRPC's own
// threads never block on a solve and the machine's cores are shared by all
// calls in arrival order (FIFO).
//
// Tasks must not block for long on anything but computation: a stream whose
// reader stalls parks its producer and frees the worker (see simulate_stream.h).
//
// Thread safety: Submit() may be called from any thread, including from inside
// a task. Stop() is called once, by the owner, from a non-worker thread.
#pragma once

#include <cstddef>
#include <deque>
#include <functional>
#include <thread>
#include <vector>

#include "sync/mutex.h"

namespace swingplate::service {

class WorkerPool {
 public:
  using Task = std::function<void()>;

  // threads == 0 means DefaultThreads(): the CPUs this process may use
  // (hardware threads, affinity and the container's cgroup CPU limit).
  explicit WorkerPool(unsigned threads);
  ~WorkerPool();  // Stop()s if still running
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  // Queues `task`. Returns false (and drops the task) once Stop() has begun.
  bool Submit(Task task) EXCLUDES(mu_);

  // Runs the tasks already queued, then joins the threads. Tasks submitted
  // while stopping are dropped; callers use cancellation to make queued work
  // finish quickly.
  void Stop() EXCLUDES(mu_);

  unsigned size() const { return static_cast<unsigned>(threads_.size()); }
  // Tasks waiting (not yet started) plus tasks running; for tests and logs.
  size_t pending() const EXCLUDES(mu_);

  static unsigned DefaultThreads();

 private:
  void Run() EXCLUDES(mu_);

  mutable Mutex mu_;
  CondVar cv_;  // a task was queued, or stopping_ was set
  std::deque<Task> queue_ GUARDED_BY(mu_);
  size_t running_ GUARDED_BY(mu_) = 0;
  bool stopping_ GUARDED_BY(mu_) = false;
  // Written by the constructor and Stop() (the owner's thread) only.
  std::vector<std::thread> threads_;
};

}  // namespace swingplate::service
