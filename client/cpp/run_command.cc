#include "run_command.h"

#include <chrono>
#include <fstream>
#include <iostream>
#include <thread>

#include "history_csv.h"
#include "rpc_error.h"
#include "summary_table.h"
#include "swingplate/v1/service.grpc.pb.h"

namespace swingplate::cli {
namespace {

void PrintEvents(std::ostream& out, const std::vector<v1::Event>& events) {
  if (events.empty()) return;
  out << "\nevents\n";
  for (const auto& e : events) {
    std::string kind = v1::Event::Kind_Name(e.kind());
    char line[160];
    std::snprintf(line, sizeof line, "  t = %.6f s  step %llu  %-20s hinge %u  value %.6g\n",
                  e.time_s(), static_cast<unsigned long long>(e.step()), kind.c_str(), e.hinge(),
                  e.value());
    out << line;
  }
}

// A resumed stream may repeat events from before the resume point.
bool SeenEvent(const std::vector<v1::Event>& events, const v1::Event& event) {
  for (const auto& e : events) {
    if (e.step() == event.step() && e.kind() == event.kind() && e.hinge() == event.hinge() &&
        e.time_s() == event.time_s()) {
      return true;
    }
  }
  return false;
}

}  // namespace

CliStatus RunScenarioCommand(const ConnectionOptions& connection, const RunOptions& options) {
  auto scenario = BuildScenario(options.scenario);
  if (!scenario.ok()) return scenario.error();
  if (options.dry_run) {
    std::cout << ToJson(*scenario, true) << "\n";
    return Success();
  }
  v1::SimulateRequest request;
  *request.mutable_scenario() = *scenario;
  request.set_include_events(options.events);
  request.set_batch_size(options.batch_size);
  auto* history = request.mutable_history();
  if (options.history_file.empty()) {
    history->set_max_samples(1);  // the summary is what we want; keep the stream tiny
  } else {
    for (const auto& c : options.channels) history->add_channels(c);
    history->set_decimation(options.decimation);
    history->set_max_samples(options.max_samples);
  }

  std::ofstream csv_file;
  if (!options.history_file.empty()) {
    csv_file.open(options.history_file);
    if (!csv_file) return InputError("cannot write '" + options.history_file + "'");
  }
  HistoryCsvWriter csv(csv_file);

  auto channel = CreateChannel(connection);
  if (!channel.ok()) return channel.error();
  auto stub = v1::SimulationService::NewStub(*channel);

  bool have_header = false;
  bool have_summary = false;
  v1::Summary summary;
  std::vector<v1::Event> events;
  uint64_t next_sample = 0;
  for (int failures = 0;;) {
    grpc::ClientContext context;
    ApplyDeadline(&context, connection, 0);
    request.set_resume_from_sample(next_sample);
    auto reader = stub->Simulate(&context, request);
    v1::SimulateResponse response;
    bool progressed = false;
    while (reader->Read(&response)) {
      progressed = true;
      switch (response.payload_case()) {
        case v1::SimulateResponse::kHeader:
          if (!have_header && !options.history_file.empty()) csv.WriteHeader(response.header());
          have_header = true;
          break;
        case v1::SimulateResponse::kBatch: {
          const auto& batch = response.batch();
          if (batch.first_sample() != next_sample) {
            context.TryCancel();
            return CliError{ExitCode::kServerError,
                            "Simulate: expected sample " + std::to_string(next_sample) +
                                ", the server sent " + std::to_string(batch.first_sample())};
          }
          if (!options.history_file.empty()) {
            if (auto written = csv.WriteBatch(batch); !written.ok()) {
              context.TryCancel();
              return written.error();
            }
          }
          next_sample += batch.count();
          break;
        }
        case v1::SimulateResponse::kEvent:
          if (!SeenEvent(events, response.event())) events.push_back(response.event());
          break;
        case v1::SimulateResponse::kSummary:
          summary = response.summary();
          have_summary = true;
          break;
        default:
          break;
      }
    }
    const grpc::Status status = reader->Finish();
    if (status.ok()) break;
    // A dropped stream resumes at the next sample once a server answers; a
    // call that delivered nothing counts as an attempt.
    failures = progressed ? 0 : failures + 1;
    if (status.error_code() != grpc::StatusCode::UNAVAILABLE || have_summary ||
        failures >= connection.max_attempts) {
      return RpcError(status, "Simulate", connection.target);
    }
    if (progressed) {
      std::cerr << "swingplate: stream interrupted (" << status.error_message()
                << "), resuming at sample " << next_sample << "\n";
      std::this_thread::sleep_for(
          std::chrono::milliseconds(100));  // a draining server answers UNAVAILABLE at once
      if (!WaitForServer(**channel, options.reconnect_s))
        return RpcError(status, "Simulate", connection.target);
    } else {
      std::this_thread::sleep_for(std::chrono::milliseconds(200 << failures));
    }
  }
  if (!have_summary) {
    return CliError{ExitCode::kServerError, "Simulate: the stream ended without a summary"};
  }
  if (!options.history_file.empty()) {
    csv_file.close();
    if (!csv_file) return InputError("error writing '" + options.history_file + "'");
    std::cerr << "wrote " << csv.rows() << " samples to " << options.history_file << "\n";
  }
  if (options.json) {
    std::cout << ToJson(summary, true) << "\n";
  } else {
    PrintSummaryTable(std::cout, summary);
    PrintEvents(std::cout, events);
  }
  if (summary.status() != v1::RUN_STATUS_OK) {
    return CliError{ExitCode::kRunStatus,
                    "the run ended " + v1::RunStatus_Name(summary.status()) +
                        (summary.message().empty() ? std::string() : ": " + summary.message())};
  }
  return Success();
}

}  // namespace swingplate::cli
