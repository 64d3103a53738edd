// The dashboard gateway: an HTTP server (cpp-httplib) that serves the page
// and relays the browser's requests to a swingplate server over the public
// gRPC API (a client like the CLI: the proto API and its stubs only).
//
// HTTP API (JSON bodies in the proto3 JSON mapping; docs/dashboard.md):
//   GET  /                          the page (and its embedded scripts, assets.h)
//   GET  /api/model-info            ModelInfo
//   GET  /api/gateway               the gateway's target and gauges
//   POST /api/simulate[?points=N]   SimulateRequest -> event stream (simulate_events.h)
//   POST /api/sweep                 SweepRequest -> event stream: header, point..., end
//   GET  /api/jobs                  ListJobsResponse (?page_size, page_token, state)
//   POST /api/jobs                  SubmitJobRequest -> Job
//   GET  /api/jobs/ID               Job
//   POST /api/jobs/ID/cancel        Job
//   GET  /api/jobs/ID/watch[?from=N]  event stream: update... (id = result index), end
//   GET  /api/jobs/ID/results.csv   every stored result as CSV
// Errors: HTTP status by gRPC code, JSON body with the field violations.
//
// Guards: request bodies over max_body_bytes get 413; POST bodies must be
// application/json (a cross-site form cannot send that without a CORS
// preflight, which the gateway never grants); the Host header must name an
// allowed host (loopback names by default: DNS rebinding); an Origin, when
// sent, must match the Host; at most max_streams event streams at once (503).
//
// Thread safety: Bind/Run/Stop as documented; handlers run on the HTTP
// server's worker threads and share only the (thread-safe) gRPC channel and
// atomics.
#pragma once

#include <httplib.h>

#include <atomic>
#include <memory>
#include <string>
#include <vector>

#include "event_stream.h"
#include "swingplate/v1/service.grpc.pb.h"

namespace swingplate::dashboard {

struct GatewayOptions {
  std::string target;                      // shown by /api/gateway
  std::string gateway_token;               // bearer token for calls without the page's own
  std::vector<std::string> allowed_hosts;  // Host names besides the loopback ones; "*" = any
  int max_streams = 16;                    // concurrent event streams
  size_t max_body_bytes = 256 * 1024;
  uint64_t default_points = 2000;  // samples per run sent to the page (decimator.h)
  uint64_t max_points = 200000;    // the largest ?points= (0 = every sample is allowed too)
  double unary_deadline_s = 30;
  int write_timeout_s = 60;  // a browser that reads nothing for this long is dropped
  StreamSettings stream;
};

class Gateway {
 public:
  Gateway(GatewayOptions options, std::shared_ptr<grpc::Channel> channel);

  // Binds the listening socket; returns the port (port 0 picks a free one) or -1.
  int Bind(const std::string& host, int port);
  // Serves until Stop() (from any thread). Returns false if it could not serve.
  bool Run();
  void Stop();

 private:
  void AddRoutes();
  httplib::Server::HandlerResponse Guard(const httplib::Request& request,
                                         httplib::Response& response) const;
  // The call's context with the bearer token, or nullptr after answering 400.
  std::unique_ptr<grpc::ClientContext> CallContext(const httplib::Request& request,
                                                   httplib::Response& response, bool unary) const;
  // A stream slot, or nullptr after answering 503.
  StreamTicket TakeStreamSlot(httplib::Response& response);
  // The JSON body into `call`; false after answering 400.
  bool ReadBody(const httplib::Request& request, httplib::Response& response,
                google::protobuf::Message* call) const;
  // ReadBody (unless `call` is null), CallContext and TakeStreamSlot; false after answering.
  bool BeginStream(const httplib::Request& request, httplib::Response& response,
                   google::protobuf::Message* call, std::unique_ptr<grpc::ClientContext>* context,
                   StreamTicket* ticket);

  void ModelInfo(const httplib::Request& request, httplib::Response& response);
  void GatewayInfo(httplib::Response& response) const;
  void Simulate(const httplib::Request& request, httplib::Response& response);
  void Sweep(const httplib::Request& request, httplib::Response& response);
  void ListJobs(const httplib::Request& request, httplib::Response& response);
  void SubmitJob(const httplib::Request& request, httplib::Response& response);
  void GetJob(const httplib::Request& request, httplib::Response& response);
  void CancelJob(const httplib::Request& request, httplib::Response& response);
  void WatchJob(const httplib::Request& request, httplib::Response& response);
  void JobResultsCsv(const httplib::Request& request, httplib::Response& response);

  GatewayOptions options_;
  std::shared_ptr<grpc::Channel> channel_;
  std::unique_ptr<swingplate::v1::SimulationService::Stub> simulation_;
  std::unique_ptr<swingplate::v1::JobService::Stub> jobs_;
  std::shared_ptr<std::atomic<int>> open_streams_ = std::make_shared<std::atomic<int>>(0);
  httplib::Server http_;
};

}  // namespace swingplate::dashboard
