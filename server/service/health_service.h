// HealthService: grpc.health.v1.Health served from the generated code of
// grpc-proto's health.proto, so server reflection can describe it (gRPC's
// built-in health service has no descriptor in the pool: reflection listed it
// and then answered "Symbol not found" for it, which broke every tool that
// walks the service list).
//
// One status per service name. The server registers "" (the whole server:
// SERVING while it accepts calls, NOT_SERVING from the start of a drain) and
// one name per service (swingplate.v1.SimulationService,
// swingplate.v1.JobService); a component whose service depends on something
// else (the job service on its database) sets its own name with SetServing().
// Check answers NOT_FOUND for names never registered (the protocol's rule);
// Watch sends the current status at once, then every change, and
// SERVICE_UNKNOWN for a name not (yet) registered, as the protocol says.
//
// Shutdown(): every status becomes NOT_SERVING and stays so (later
// SetServing() calls are ignored), so probes see the drain; EndWatches() then
// ends the open Watch streams with UNAVAILABLE (clients retry elsewhere),
// because a server shutdown waits for every open call.
//
// Thread safety: every method may be called from any thread. One mutex
// guards the statuses and the set of watchers; each watcher decides under its
// own mutex and starts its write outside it (lock order: service, then watcher).
#pragma once

#include <map>
#include <set>
#include <string>
#include <string_view>

#include "grpc/health/v1/health.grpc.pb.h"
#include "sync/mutex.h"

namespace swingplate::service {

class HealthWatcher;

class HealthService final : public grpc::health::v1::Health::CallbackService {
 public:
  using ServingStatus = grpc::health::v1::HealthCheckResponse::ServingStatus;

  HealthService() = default;
  HealthService(const HealthService&) = delete;
  HealthService& operator=(const HealthService&) = delete;

  // Registers `service` ("" = the whole server) if new and sets its status;
  // watchers of that name are told. Ignored after Shutdown().
  void SetServing(std::string_view service, bool serving) EXCLUDES(mu_);
  // SetServing() for every registered name.
  void SetAllServing(bool serving) EXCLUDES(mu_);
  // The status Check would report; SERVICE_UNKNOWN for an unregistered name.
  ServingStatus Status(std::string_view service) const EXCLUDES(mu_);

  // Every status NOT_SERVING from now on.
  void Shutdown() EXCLUDES(mu_);
  // Ends every open Watch stream (UNAVAILABLE); later Watch calls end at once.
  void EndWatches() EXCLUDES(mu_);

  grpc::ServerUnaryReactor* Check(grpc::CallbackServerContext* context,
                                  const grpc::health::v1::HealthCheckRequest* request,
                                  grpc::health::v1::HealthCheckResponse* response) override;
  grpc::ServerWriteReactor<grpc::health::v1::HealthCheckResponse>* Watch(
      grpc::CallbackServerContext* context,
      const grpc::health::v1::HealthCheckRequest* request) override;

 private:
  friend class HealthWatcher;
  ServingStatus StatusLocked(std::string_view service) const REQUIRES(mu_);
  void SetLocked(const std::string& service, ServingStatus status) REQUIRES(mu_);
  void Unregister(HealthWatcher* watcher) EXCLUDES(mu_);

  mutable Mutex mu_;
  std::map<std::string, ServingStatus, std::less<>> statuses_ GUARDED_BY(mu_);
  std::set<HealthWatcher*> watchers_ GUARDED_BY(mu_);
  bool shut_down_ GUARDED_BY(mu_) = false;
  bool watches_ended_ GUARDED_BY(mu_) = false;
};

}  // namespace swingplate::service
