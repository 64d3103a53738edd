#include "gateway.h"

#include <chrono>

#include "assets.h"
#include "call_auth.h"
#include "json_api.h"
#include "request_params.h"
#include "simulate_events.h"
#include "text/excerpt.h"

namespace swingplate::dashboard {
namespace {

namespace v1 = swingplate::v1;
constexpr const char* kJson = "application/json";

// "host:port" / "[v6]:port" -> the host part.
std::string HostName(const std::string& host_header) {
  if (!host_header.empty() && host_header.front() == '[') {
    const size_t end = host_header.find(']');
    return end == std::string::npos ? host_header : host_header.substr(0, end + 1);
  }
  return host_header.substr(0, host_header.find(':'));
}

void SetDeadline(grpc::ClientContext* context, double seconds) {
  context->set_deadline(std::chrono::system_clock::now() +
                        std::chrono::milliseconds(static_cast<int64_t>(seconds * 1e3)));
}

}  // namespace

Gateway::Gateway(GatewayOptions options, std::shared_ptr<grpc::Channel> channel)
    : options_(std::move(options)),
      channel_(std::move(channel)),
      simulation_(v1::SimulationService::NewStub(channel_)),
      jobs_(v1::JobService::NewStub(channel_)) {
  // One HTTP worker per event stream, plus some for pages and unary calls
  // (keep-alive connections hold a worker while idle, up to 5 s).
  const size_t workers = static_cast<size_t>(options_.max_streams) + 8;
  http_.new_task_queue = [workers] { return new httplib::ThreadPool(workers); };
  http_.set_payload_max_length(options_.max_body_bytes);
  http_.set_write_timeout(options_.write_timeout_s, 0);
  http_.set_tcp_nodelay(true);
  http_.set_pre_routing_handler(
      [this](const httplib::Request& request, httplib::Response& response) {
        return Guard(request, response);
      });
  AddRoutes();
}

int Gateway::Bind(const std::string& host, int port) {
  if (port == 0) return http_.bind_to_any_port(host);
  return http_.bind_to_port(host, port) ? port : -1;
}

bool Gateway::Run() { return http_.listen_after_bind(); }

void Gateway::Stop() { http_.stop(); }

httplib::Server::HandlerResponse Gateway::Guard(const httplib::Request& request,
                                                httplib::Response& response) const {
  using HR = httplib::Server::HandlerResponse;
  const std::string host = request.get_header_value("Host");
  const std::string name = HostName(host);
  bool allowed = host.empty() || name == "localhost" || name == "127.0.0.1" || name == "[::1]";
  for (const std::string& extra : options_.allowed_hosts) allowed |= extra == "*" || extra == name;
  if (!allowed) {
    response.status = 403;
    response.set_content(FieldErrorJson("Host", "this gateway does not serve " + Excerpt(name) +
                                                    " (see --allow-host)"),
                         kJson);
    return HR::Handled;
  }
  const std::string origin = request.get_header_value("Origin");
  if (!origin.empty() && origin != "http://" + host && origin != "https://" + host) {
    response.status = 403;
    response.set_content(
        FieldErrorJson("Origin", "cross-origin requests are not served: " + Excerpt(origin)),
        kJson);
    return HR::Handled;
  }
  if (request.method == "POST" &&
      request.get_header_value("Content-Type").rfind("application/json", 0) != 0) {
    response.status = 415;
    response.set_content(FieldErrorJson("Content-Type", "must be application/json"), kJson);
    return HR::Handled;
  }
  return HR::Unhandled;
}

std::unique_ptr<grpc::ClientContext> Gateway::CallContext(const httplib::Request& request,
                                                          httplib::Response& response,
                                                          bool unary) const {
  std::string problem;
  auto context =
      MakeCallContext(request.get_header_value("Authorization"), options_.gateway_token, &problem);
  if (!context) {
    response.status = 400;
    response.set_content(FieldErrorJson("Authorization", problem), kJson);
    return nullptr;
  }
  if (unary) SetDeadline(context.get(), options_.unary_deadline_s);
  return context;
}

StreamTicket Gateway::TakeStreamSlot(httplib::Response& response) {
  auto open = open_streams_;
  if (open->fetch_add(1) >= options_.max_streams) {
    open->fetch_sub(1);
    response.status = 503;
    response.set_content(FieldErrorJson("streams", "the gateway already relays " +
                                                       std::to_string(options_.max_streams) +
                                                       " streams (--max-streams)"),
                         kJson);
    return nullptr;
  }
  // Released when the stream's response is destroyed.
  struct Slot {
    std::shared_ptr<std::atomic<int>> open;
    ~Slot() {
      if (open) open->fetch_sub(1);
    }
  };
  auto slot = std::make_shared<Slot>();
  slot->open = std::move(open);
  return slot;
}

void Gateway::AddRoutes() {
  for (const Asset& asset : Assets()) {
    http_.Get(std::string(asset.path), [&asset](const httplib::Request&, httplib::Response& res) {
      res.set_header("Cache-Control", "no-cache");
      res.set_header("X-Content-Type-Options", "nosniff");
      res.set_content(asset.bytes.data(), asset.bytes.size(), std::string(asset.content_type));
    });
  }
  using Req = const httplib::Request&;
  using Res = httplib::Response&;
  http_.Get("/api/model-info", [this](Req q, Res s) { ModelInfo(q, s); });
  http_.Get("/api/gateway", [this](Req, Res s) { GatewayInfo(s); });
  http_.Post("/api/simulate", [this](Req q, Res s) { Simulate(q, s); });
  http_.Post("/api/sweep", [this](Req q, Res s) { Sweep(q, s); });
  http_.Get("/api/jobs", [this](Req q, Res s) { ListJobs(q, s); });
  http_.Post("/api/jobs", [this](Req q, Res s) { SubmitJob(q, s); });
  const std::string job = R"(/api/jobs/([A-Za-z0-9._~-]{1,128}))";
  http_.Get(job, [this](Req q, Res s) { GetJob(q, s); });
  http_.Post(job + "/cancel", [this](Req q, Res s) { CancelJob(q, s); });
  http_.Get(job + "/watch", [this](Req q, Res s) { WatchJob(q, s); });
  http_.Get(job + "/results.csv", [this](Req q, Res s) { JobResultsCsv(q, s); });
  http_.set_error_handler([](Req, Res s) {
    if (s.body.empty()) {
      s.set_content(
          FieldErrorJson("path", "no such resource (HTTP " + std::to_string(s.status) + ")"),
          kJson);
    }
  });
}

void Gateway::ModelInfo(const httplib::Request& request, httplib::Response& response) {
  auto context = CallContext(request, response, true);
  if (!context) return;
  v1::ModelInfo info;
  const grpc::Status status = simulation_->GetModelInfo(context.get(), {}, &info);
  response.status = HttpStatusFor(status.error_code());
  response.set_content(status.ok() ? ToJson(info) : ErrorJson(status), kJson);
}

void Gateway::GatewayInfo(httplib::Response& response) const {
  std::string json = R"({"target":)" + JsonString(options_.target);
  json += R"(,"open_streams":)" + std::to_string(open_streams_->load());
  json += R"(,"max_streams":)" + std::to_string(options_.max_streams);
  json += R"(,"active_calls":)" + std::to_string(PumpGauges::active_calls.load());
  json += R"(,"queued_messages":)" + std::to_string(PumpGauges::queued_messages.load());
  json += R"(,"queued_bytes":)" + std::to_string(PumpGauges::queued_bytes.load());
  json += R"(,"cancelled_calls":)" + std::to_string(PumpGauges::cancelled_calls.load());
  json += R"(,"default_points":)" + std::to_string(options_.default_points);
  json +=
      R"(,"token_configured":)" + std::string(options_.gateway_token.empty() ? "false" : "true");
  json += "}";
  response.set_content(json, kJson);
}

bool Gateway::ReadBody(const httplib::Request& request, httplib::Response& response,
                       google::protobuf::Message* call) const {
  std::string error;
  if (ParseJson(request.body, call, &error)) return true;
  response.status = 400;
  response.set_content(error, kJson);
  return false;
}

bool Gateway::BeginStream(const httplib::Request& request, httplib::Response& response,
                          google::protobuf::Message* call,
                          std::unique_ptr<grpc::ClientContext>* context, StreamTicket* ticket) {
  if (call && !ReadBody(request, response, call)) return false;
  *context = CallContext(request, response, false);
  if (!*context) return false;
  *ticket = TakeStreamSlot(response);
  return *ticket != nullptr;
}

void Gateway::Simulate(const httplib::Request& request, httplib::Response& response) {
  uint64_t points = options_.default_points;
  if (!ParseCount(request, "points", options_.max_points, &points, response)) return;
  auto call = std::make_shared<v1::SimulateRequest>();
  std::unique_ptr<grpc::ClientContext> context;
  StreamTicket ticket;
  if (!BeginStream(request, response, call.get(), &context, &ticket)) return;
  auto events = std::make_shared<SimulateEvents>(points);
  StreamScript<v1::SimulateResponse> script{
      [events](v1::SimulateResponse& m) { return events->OnMessage(m); }, EndEvents};
  ServeEventStream<v1::SimulateResponse>(
      response, std::move(context),
      [this, call](grpc::ClientContext* c) { return simulation_->Simulate(c, *call); },
      std::move(script), std::move(ticket), options_.stream);
}

void Gateway::Sweep(const httplib::Request& request, httplib::Response& response) {
  auto call = std::make_shared<v1::SweepRequest>();
  std::unique_ptr<grpc::ClientContext> context;
  StreamTicket ticket;
  if (!BeginStream(request, response, call.get(), &context, &ticket)) return;
  StreamScript<v1::SweepResponse> script{
      [](v1::SweepResponse& m) { return SseEvent(m.has_header() ? "header" : "point", ToJson(m)); },
      EndEvents};
  ServeEventStream<v1::SweepResponse>(
      response, std::move(context),
      [this, call](grpc::ClientContext* c) { return simulation_->RunSweep(c, *call); },
      std::move(script), std::move(ticket), options_.stream);
}

}  // namespace swingplate::dashboard
