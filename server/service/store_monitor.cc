#include "service/store_monitor.h"

#include <utility>

#include "service/call_log.h"

namespace swingplate::service {

StoreMonitor::StoreMonitor(JobStore* store, HealthService* health, const char* health_name,
                           std::function<void()> on_answer, std::chrono::milliseconds period)
    : store_(store),
      health_(health),
      name_(health_name),
      on_answer_(std::move(on_answer)),
      period_(period) {
  thread_ = std::thread([this] { Loop(); });
}

StoreMonitor::~StoreMonitor() { Stop(); }

void StoreMonitor::Stop() {
  {
    MutexLock lock(&mu_);
    stop_ = true;
  }
  cv_.NotifyAll();
  if (thread_.joinable()) thread_.join();
}

void StoreMonitor::Loop() {
  bool serving = true;  // as the server set it when it started listening
  MutexLock lock(&mu_);
  while (!stop_) {
    mu_.Unlock();
    const Status ping = store_->Ping();  // reconnects when the database is back
    if (ping.ok() != serving) {
      serving = ping.ok();
      health_->SetServing(name_, serving);
      if (serving) {
        Log(LogLevel::kInfo, "job database answers again", {});
      } else {
        Log(LogLevel::kWarning, "job database unusable", {{"error", ping.message()}});
      }
    }
    if (ping.ok() && on_answer_) on_answer_();
    mu_.Lock();
    cv_.WaitUntil(&mu_, std::chrono::steady_clock::now() + period_);
  }
}

}  // namespace swingplate::service
