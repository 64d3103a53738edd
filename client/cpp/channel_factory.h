// Channel factory: turns the user's connection flags into a gRPC channel.
// - any gRPC target: "host:port", "ipv4:127.0.0.1:P1,127.0.0.1:P2",
//   "dns:///name:port" (a headless Kubernetes service), "unix:/path";
// - client-side round-robin over every address the target resolves to (gRPC's
//   own load balancing, set in the service config), so sweeps spread over replicas;
// - a retry policy (service config) that retries UNAVAILABLE on the unary
//   methods (all of them are safe to repeat: SubmitJob is idempotent on request_id);
// - TLS with an optional CA bundle, client certificate and name override;
// - a bearer token (bearer_token.h) sent with every call;
// - per-call deadlines.
//
// Thread safety: pure functions; the returned channel is thread-safe.
#pragma once

#include <grpcpp/grpcpp.h>

#include <memory>
#include <string>

#include "cli_result.h"

namespace swingplate::cli {

struct ConnectionOptions {
  std::string target = "127.0.0.1:50051";
  // Deadline of each call in seconds; 0 = the command's default (unary calls:
  // kDefaultUnaryDeadlineS, streams: none).
  double timeout_s = 0;
  std::string load_balancing = "round_robin";  // or "pick_first"
  int max_attempts = 4;                        // unary calls on UNAVAILABLE, 1..5 (gRPC caps at 5)
  bool tls = false;
  std::string ca_cert_file;     // PEM roots; empty = system roots
  std::string cert_file;        // PEM client certificate (mutual TLS)
  std::string key_file;         // PEM client key
  std::string tls_server_name;  // expected server name if it differs from the target
  std::string token;            // bearer token for every call; "" = none (bearer_token.h)
};

inline constexpr double kDefaultUnaryDeadlineS = 60.0;

// The service config JSON (load balancing + retry policy) for `options`.
std::string ServiceConfigJson(const ConnectionOptions& options);

CliResult<std::shared_ptr<grpc::Channel>> CreateChannel(const ConnectionOptions& options);

// Blocks until the channel has a connection to some server (true) or
// `seconds` have passed (false): how a client waits out a server restart
// before resuming a stream.
bool WaitForServer(grpc::Channel& channel, double seconds);

// Applies the deadline for one call: `options.timeout_s` if set, else
// `default_s` (0 = no deadline).
void ApplyDeadline(grpc::ClientContext* context, const ConnectionOptions& options,
                   double default_s);

}  // namespace swingplate::cli
