// SwingplateServer: the whole gRPC server wired together: worker pool, job
// store (a SQLite file or a PostgreSQL database) and job manager, SimulationService and JobService,
// grpc.health.v1 (service/health_service.h: "" and one name per service),
// server reflection v1 and v1alpha (service/reflection_service.h), optional TLS,
// authentication (service/authenticator.h). The binary's
// main() only parses flags into ServerOptions; tests start the same object
// in-process on port 0.
//
// Health: every name NOT_SERVING until the server listens, then SERVING;
// a component may set its own service's name later (health()); the job
// service's is NOT_SERVING while its database cannot be reached
// (store_monitor.h).
//
// Shutdown (SIGTERM in the binary): health turns NOT_SERVING (for an optional
// drain delay the server still accepts calls), running jobs are
// paused (they stay unfinished in the store and resume at the next start),
// job watchers end with UNAVAILABLE, calls in progress get `grace` to finish
// and are cancelled after it, then the workers stop.
//
// Thread safety: Start() and Shutdown() from one controlling thread; the
// accessors may be used from any thread while the server runs.
#pragma once

#include <grpcpp/grpcpp.h>

#include <chrono>
#include <memory>
#include <string>
#include <vector>

#include "service/job_manager.h"
#include "service/job_store.h"
#include "service/service_environment.h"
#include "service/worker_pool.h"
#include "status/status.h"

namespace swingplate::service {

struct ServerOptions {
  std::string listen = "127.0.0.1:50051";  // host:port; port 0 picks a free port
  unsigned threads = 0;                    // workers; 0 = the CPUs this process may use
  // The job store (db_target.h): a SQLite file (PATH or sqlite:PATH) or a
  // PostgreSQL URI (postgresql://...); db_password_file, if set, holds the
  // PostgreSQL password (first line), instead of the URI or PGPASSFILE.
  std::string db_path = "swingplate-jobs.sqlite";
  std::string db_password_file;
  ServiceLimits limits;
  JobRetention job_retention;
  std::string tls_cert_file;  // PEM; both or neither
  std::string tls_key_file;
  // Authentication (authenticator.h, docs/security.md): bearer tokens from a
  // token file, and/or client certificates verified against this CA bundle
  // (needs TLS). With neither, only loopback addresses unless
  // allow_unauthenticated.
  std::string token_file;
  std::string tls_client_ca_file;   // PEM
  std::vector<std::string> admins;  // principals that see and cancel every job
  bool allow_unauthenticated = false;
  size_t stream_queue_messages = 8;
  std::chrono::milliseconds park_after{100};
  uint32_t max_stream_restarts = 2;  // see ServiceEnvironment
  std::chrono::milliseconds stream_stall_timeout{30'000};
  // Connections older than this get an HTTP/2 GOAWAY, so long-lived clients
  // reconnect and a load balancer can spread them over new replicas. Calls
  // in flight on the old connection run to completion. 0 = no limit.
  std::chrono::milliseconds max_connection_age{0};
};

class Authenticator;
class SimulationServiceImpl;
class StreamSlots;
class JobServiceImpl;
class HealthService;
class ReflectionDatabase;
class StoreMonitor;

// The health names of the two services (their full proto names).
extern const char* const kSimulationServiceName;
extern const char* const kJobServiceName;

class SwingplateServer {
 public:
  static Result<std::unique_ptr<SwingplateServer>> Start(const ServerOptions& options);
  ~SwingplateServer();  // Shutdown(0) unless done (defined where the members' types are complete)

  int port() const { return port_; }
  // Reports NOT_SERVING and keeps serving for `drain_delay` (so probes and
  // load balancers move new work elsewhere), then drains within `grace`.
  void Shutdown(std::chrono::milliseconds grace,
                std::chrono::milliseconds drain_delay = std::chrono::milliseconds(0));

  WorkerPool& pool() { return *pool_; }
  JobManager& jobs() { return *jobs_; }
  // Per-service health: e.g. health().SetServing(kJobServiceName, false)
  // while the job store is unusable (also reachable as environment().health).
  HealthService& health() { return *health_; }
  const ServiceEnvironment& environment() const { return env_; }

 private:
  SwingplateServer() = default;

  std::unique_ptr<Authenticator> auth_;
  std::unique_ptr<JobStore> store_;
  std::unique_ptr<WorkerPool> pool_;
  std::unique_ptr<WorkerPool> control_;
  std::unique_ptr<WorkerPool> writer_;
  std::unique_ptr<StreamSlots> streams_;
  ServiceEnvironment env_;
  std::unique_ptr<JobManager> jobs_;
  std::unique_ptr<SimulationServiceImpl> simulation_;
  std::unique_ptr<JobServiceImpl> job_service_;
  std::unique_ptr<HealthService> health_;
  std::unique_ptr<ReflectionDatabase> reflection_;
  std::unique_ptr<grpc::Service> reflection_v1_;
  std::unique_ptr<grpc::Service> reflection_v1alpha_;
  std::unique_ptr<grpc::Server> server_;
  std::unique_ptr<StoreMonitor> store_monitor_;  // the job service's health follows the store
  int port_ = 0;
  bool shut_down_ = false;
};

}  // namespace swingplate::service
