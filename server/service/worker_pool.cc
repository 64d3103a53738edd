#include "service/worker_pool.h"

#include <utility>

#include "service/call_guard.h"
#include "service/cpu_budget.h"

namespace swingplate::service {

unsigned WorkerPool::DefaultThreads() { return AvailableCpus(); }

WorkerPool::WorkerPool(unsigned threads) {
  if (threads == 0) threads = DefaultThreads();
  threads_.reserve(threads);
  for (unsigned i = 0; i < threads; ++i) threads_.emplace_back([this] { Run(); });
}

WorkerPool::~WorkerPool() { Stop(); }

bool WorkerPool::Submit(Task task) {
  {
    MutexLock lock(&mu_);
    if (stopping_) return false;
    queue_.push_back(std::move(task));
  }
  cv_.NotifyOne();
  return true;
}

void WorkerPool::Stop() {
  {
    MutexLock lock(&mu_);
    if (stopping_ && threads_.empty()) return;
    stopping_ = true;
  }
  cv_.NotifyAll();
  for (std::thread& t : threads_) {
    if (t.joinable()) t.join();
  }
  threads_.clear();
}

size_t WorkerPool::pending() const {
  MutexLock lock(&mu_);
  return queue_.size() + running_;
}

void WorkerPool::Run() {
  for (;;) {
    Task task;
    {
      MutexLock lock(&mu_);
      while (!stopping_ && queue_.empty()) cv_.Wait(&mu_);
      if (queue_.empty()) return;  // stopping and drained
      task = std::move(queue_.front());
      queue_.pop_front();
      ++running_;
    }
    // The last line of defence: a task's own code converts its failures into
    // its call's status (call_guard.h); an exception that still gets here is
    // logged by Guard instead of ending the process.
    (void)Guard("worker task", task);
    MutexLock lock(&mu_);
    --running_;
  }
}

}  // namespace swingplate::service
