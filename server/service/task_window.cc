#include "service/task_window.h"

#include <algorithm>
#include <utility>

#include "service/call_guard.h"

namespace swingplate::service {

std::shared_ptr<TaskWindow> TaskWindow::Create(WorkerPool* pool, std::vector<uint64_t> items,
                                               unsigned window, Run run, Done done, Gate gate) {
  return std::shared_ptr<TaskWindow>(new TaskWindow(pool, std::move(items), window, std::move(run),
                                                    std::move(done), std::move(gate)));
}

TaskWindow::TaskWindow(WorkerPool* pool, std::vector<uint64_t> items, unsigned window, Run run,
                       Done done, Gate gate)
    : pool_(pool),
      items_(std::move(items)),
      window_(std::max(1u, window)),
      run_(std::move(run)),
      done_(std::move(done)),
      gate_(std::move(gate)) {}

void TaskWindow::Pump() {
  auto self = shared_from_this();
  for (;;) {
    // Room is checked, then the gate asked outside the lock (it may take other
    // locks: the outlet), then the item taken under the lock again. Taking the
    // item before the gate and handing it back after a refusal would race with
    // another Pump that took the next one: an item run twice, one never.
    if (!HasRoom()) break;
    if (gate_ && !gate_()) break;
    uint64_t item = 0;
    {
      MutexLock lock(&mu_);
      if (!HasRoomLocked()) break;
      item = items_[next_++];
      ++in_flight_;
    }
    // Finished() runs whatever the item does: a run that throws (its owner
    // should have guarded it) stops the window instead of hanging it. A
    // Submit that throws (no memory for the task) counts as refused.
    bool submitted = false;
    (void)Guard("task window", [&] {
      submitted = pool_->Submit([self, item] {
        if (!Guard("task window item", [&] { self->run_(item); }).ok()) self->Stop();
        self->Finished();
      });
    });
    if (!submitted) {
      MutexLock lock(&mu_);
      --in_flight_;
      stopped_ = true;
      break;
    }
  }
  bool call_done;
  bool stopped;
  {
    MutexLock lock(&mu_);
    call_done = TakeDoneLocked();
    stopped = stopped_;
  }
  if (call_done) done_(stopped);
}

void TaskWindow::Stop() {
  bool call_done;
  {
    MutexLock lock(&mu_);
    stopped_ = true;
    call_done = TakeDoneLocked();
  }
  if (call_done) done_(true);
}

bool TaskWindow::HasRoom() const {
  MutexLock lock(&mu_);
  return HasRoomLocked();
}

bool TaskWindow::HasRoomLocked() const {
  return !stopped_ && next_ < items_.size() && in_flight_ < window_;
}

uint64_t TaskWindow::finished() const {
  MutexLock lock(&mu_);
  return finished_;
}

void TaskWindow::Finished() {
  {
    MutexLock lock(&mu_);
    --in_flight_;
    ++finished_;
  }
  Pump();
}

bool TaskWindow::TakeDoneLocked() {
  if (done_called_ || in_flight_ > 0) return false;
  if (!stopped_ && next_ < items_.size()) return false;
  done_called_ = true;
  return true;
}

}  // namespace swingplate::service
