// StoreMonitor: keeps the job service's health name in step with its job
// store: it pings the store once per period (JobStore::Ping), NOT_SERVING
// while the database does not answer (the job calls answer UNAVAILABLE),
// SERVING again once it does; the simulation service is not affected. The
// ping also reconnects, so a replica that its readiness probe took out of a
// load balancer, and that therefore gets no calls, comes back by itself.
// `on_answer` runs (on the monitor's thread) after every ping the database
// answers: the server resumes there the jobs it could not resume before.
//
// Thread safety: one thread of its own; the constructor and Stop() from the
// server's controlling thread.
#pragma once

#include <chrono>
#include <functional>
#include <thread>

#include "service/health_service.h"
#include "service/job_store.h"
#include "sync/mutex.h"

namespace swingplate::service {

class StoreMonitor {
 public:
  StoreMonitor(JobStore* store, HealthService* health, const char* health_name,
               std::function<void()> on_answer,
               std::chrono::milliseconds period = std::chrono::seconds(1));
  ~StoreMonitor();  // Stop()
  StoreMonitor(const StoreMonitor&) = delete;
  StoreMonitor& operator=(const StoreMonitor&) = delete;
  // Ends the thread; health is left as it is (shutdown sets its own).
  void Stop();

 private:
  void Loop();

  JobStore* const store_;
  HealthService* const health_;
  const char* const name_;
  const std::function<void()> on_answer_;
  const std::chrono::milliseconds period_;
  Mutex mu_;
  CondVar cv_;
  bool stop_ GUARDED_BY(mu_) = false;
  std::thread thread_;  // last: started when the rest exists
};

}  // namespace swingplate::service
