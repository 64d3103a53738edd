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
    std::lock_guard<std::mutex> lock(mu_);
    if (stopping_) return false;
    queue_.push_back(std::move(task));
  }
  cv_.notify_one();
  return true;
}

void WorkerPool::Stop() {
  {
    std::lock_guard<std::mutex> lock(mu_);
    if (stopping_ && threads_.empty()) return;
    stopping_ = true;
  }
  cv_.notify_all();
  for (std::thread& t : threads_) {
    if (t.joinable()) t.join();
  }
  threads_.clear();
}

size_t WorkerPool::pending() const {
  std::lock_guard<std::mutex> lock(mu_);
  return queue_.size() + running_;
}

void WorkerPool::Run() {
  for (;;) {
    Task task;
    {
      std::unique_lock<std::mutex> lock(mu_);
      cv_.wait(lock, [this] { return stopping_ || !queue_.empty(); });
      if (queue_.empty()) return;  // stopping and drained
      task = std::move(queue_.front());
      queue_.pop_front();
      ++running_;
    }
    // The last line of defence: a task's own code converts its failures into
    // its call's status (call_guard.h); an exception that still gets here is
    // logged by Guard instead of ending the process.
    (void)Guard("worker task", task);
    std::lock_guard<std::mutex> lock(mu_);
    --running_;
  }
}

}  // namespace swingplate::service
