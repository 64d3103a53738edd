// The Jobs part of the gateway's HTTP API (gateway.h): unary calls answered
// as JSON, a job's watch relayed as an event stream, results as CSV.
#include "call_auth.h"
#include "gateway.h"
#include "job_results_csv.h"
#include "json_api.h"
#include "request_params.h"
#include "text/excerpt.h"

namespace swingplate::dashboard {
namespace {

namespace v1 = swingplate::v1;
constexpr const char* kJson = "application/json";

void Answer(const grpc::Status& status, const google::protobuf::Message& reply,
            httplib::Response& response) {
  response.status = HttpStatusFor(status.error_code());
  response.set_content(status.ok() ? ToJson(reply) : ErrorJson(status), kJson);
}

}  // namespace

void Gateway::ListJobs(const httplib::Request& request, httplib::Response& response) {
  v1::ListJobsRequest call;
  uint64_t page_size = 50;
  if (!ParseCount(request, "page_size", 1000, &page_size, response)) return;
  call.set_page_size(static_cast<uint32_t>(page_size));
  const std::string token = request.get_param_value("page_token");
  if (token.size() > 256) {
    response.status = 400;
    response.set_content(FieldErrorJson("page_token", "longer than 256 bytes"), kJson);
    return;
  }
  call.set_page_token(token);
  if (request.has_param("state")) {
    v1::JobState state;
    if (!v1::JobState_Parse(request.get_param_value("state"), &state)) {
      response.status = 400;
      response.set_content(FieldErrorJson("state", "not a JobState name: " +
                                                       Excerpt(request.get_param_value("state"))),
                           kJson);
      return;
    }
    call.set_state(state);
  }
  auto context = CallContext(request, response, true);
  if (!context) return;
  v1::ListJobsResponse reply;
  Answer(jobs_->ListJobs(context.get(), call, &reply), reply, response);
}

void Gateway::SubmitJob(const httplib::Request& request, httplib::Response& response) {
  v1::SubmitJobRequest call;
  if (!ReadBody(request, response, &call)) return;
  auto context = CallContext(request, response, true);
  if (!context) return;
  v1::Job reply;
  Answer(jobs_->SubmitJob(context.get(), call, &reply), reply, response);
}

void Gateway::GetJob(const httplib::Request& request, httplib::Response& response) {
  v1::GetJobRequest call;
  call.set_job_id(request.matches[1]);
  auto context = CallContext(request, response, true);
  if (!context) return;
  v1::Job reply;
  Answer(jobs_->GetJob(context.get(), call, &reply), reply, response);
}

void Gateway::CancelJob(const httplib::Request& request, httplib::Response& response) {
  v1::CancelJobRequest call;
  call.set_job_id(request.matches[1]);
  auto context = CallContext(request, response, true);
  if (!context) return;
  v1::Job reply;
  Answer(jobs_->CancelJob(context.get(), call, &reply), reply, response);
}

void Gateway::WatchJob(const httplib::Request& request, httplib::Response& response) {
  auto call = std::make_shared<v1::WatchJobRequest>();
  call->set_job_id(request.matches[1]);
  uint64_t from = 0;
  if (!ParseCount(request, "from", UINT64_MAX, &from, response)) return;
  call->set_from_index(from);
  std::unique_ptr<grpc::ClientContext> context;
  StreamTicket ticket;
  if (!BeginStream(request, response, nullptr, &context, &ticket)) return;
  StreamScript<v1::JobUpdate> script{[](v1::JobUpdate& m) {
                                       return m.has_result()
                                                  ? SseEvent("update", ToJson(m), m.result_index())
                                                  : SseEvent("update", ToJson(m));
                                     },
                                     EndEvents};
  ServeEventStream<v1::JobUpdate>(
      response, std::move(context),
      [this, call](grpc::ClientContext* c) { return jobs_->WatchJob(c, *call); }, std::move(script),
      std::move(ticket), options_.stream);
}

void Gateway::JobResultsCsv(const httplib::Request& request, httplib::Response& response) {
  // The first page is fetched here, so an unknown job is a 404, not a broken download.
  const std::string job_id = request.matches[1];
  const std::string authorization = request.get_header_value("Authorization");
  auto fetch = [this, job_id, authorization](uint64_t start, v1::GetJobResultsResponse* reply) {
    std::string problem;
    auto context = MakeCallContext(authorization, options_.gateway_token, &problem);
    context->set_deadline(
        std::chrono::system_clock::now() +
        std::chrono::milliseconds(static_cast<int64_t>(options_.unary_deadline_s * 1e3)));
    v1::GetJobResultsRequest call;
    call.set_job_id(job_id);
    call.set_start_index(start);
    call.set_page_size(1000);
    return jobs_->GetJobResults(context.get(), call, reply);
  };
  {
    std::string problem;
    if (!MakeCallContext(authorization, options_.gateway_token, &problem)) {
      response.status = 400;
      response.set_content(FieldErrorJson("Authorization", problem), kJson);
      return;
    }
  }
  auto page = std::make_shared<v1::GetJobResultsResponse>();
  if (grpc::Status status = fetch(0, page.get()); !status.ok()) {
    response.status = HttpStatusFor(status.error_code());
    response.set_content(ErrorJson(status), kJson);
    return;
  }
  auto fields = std::make_shared<std::vector<std::string>>();
  if (page->results_size() > 0) {
    for (const auto& p : page->results(0).parameters()) fields->push_back(p.field());
  }
  response.set_header("Content-Disposition", "attachment; filename=\"" + job_id + ".csv\"");
  auto header_sent = std::make_shared<bool>(false);
  response.set_chunked_content_provider(
      "text/csv; charset=utf-8",
      [page, fields, header_sent, fetch](size_t, httplib::DataSink& sink) {
        std::string text;
        if (!*header_sent) {
          text = CsvHeader(*fields);
          *header_sent = true;
        }
        for (const auto& r : page->results()) text += CsvRow(r, *fields);
        if (!text.empty() && !sink.write(text.data(), text.size())) return false;
        const uint64_t next = page->next_index();
        if (next == 0) {
          sink.done();
          return true;
        }
        page->Clear();
        return fetch(next, page.get()).ok();  // a failed page ends the download short
      });
}

}  // namespace swingplate::dashboard
