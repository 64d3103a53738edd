#include "jobs_command.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <functional>
#include <iostream>
#include <memory>
#include <random>
#include <thread>

#include "info_command.h"
#include "point_writers.h"
#include "progress_bar.h"
#include "rpc_error.h"
#include "scenario_input.h"
#include "swingplate/v1/service.grpc.pb.h"

namespace swingplate::cli {
namespace {

std::string JobStateName(v1::JobState state) {
  std::string name = v1::JobState_Name(state);
  const std::string prefix = "JOB_STATE_";
  if (name.rfind(prefix, 0) == 0) name.erase(0, prefix.size());
  return name;
}

bool Terminal(v1::JobState state) {
  return state == v1::JOB_STATE_SUCCEEDED || state == v1::JOB_STATE_FAILED ||
         state == v1::JOB_STATE_CANCELLED;
}

std::string UtcTime(double unix_s) {
  if (unix_s <= 0) return "-";
  const std::time_t t = static_cast<std::time_t>(unix_s);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%d %H:%M:%S", &tm);
  return text;
}

void PrintJob(std::ostream& out, const v1::Job& job) {
  const auto& p = job.progress();
  out << "job " << job.job_id();
  if (!job.label().empty()) out << " (" << job.label() << ")";
  out << "\n  state     " << JobStateName(job.state()) << "\n  progress  " << p.done() << "/"
      << p.total() << " points";
  if (p.elapsed_s() > 0) out << ", " << ProgressBar::FormatDuration(p.elapsed_s()) << " elapsed";
  if (!Terminal(job.state()) && p.estimated_remaining_s() > 0) {
    out << ", about " << ProgressBar::FormatDuration(p.estimated_remaining_s()) << " left";
  }
  out << "\n  created   " << UtcTime(job.created_unix_s()) << " UTC\n  started   "
      << UtcTime(job.started_unix_s()) << " UTC\n  finished  " << UtcTime(job.finished_unix_s())
      << " UTC\n  request   " << job.request_id() << "\n";
  if (!job.error().empty()) out << "  error     " << job.error() << "\n";
}

// The outcome of a finished job as an exit status.
CliStatus JobOutcome(const v1::Job& job) {
  if (job.state() == v1::JOB_STATE_SUCCEEDED) return Success();
  if (job.state() == v1::JOB_STATE_FAILED) {
    return CliError{ExitCode::kFailure, "job " + job.job_id() + " failed: " + job.error()};
  }
  if (job.state() == v1::JOB_STATE_CANCELLED) {
    return CliError{ExitCode::kFailure, "job " + job.job_id() + " was cancelled"};
  }
  return CliError{ExitCode::kFailure,
                  "job " + job.job_id() + " has not finished (" + JobStateName(job.state()) + ")"};
}

std::string RandomRequestId() {
  std::random_device device;
  std::mt19937_64 bits(device() ^ static_cast<uint64_t>(
                                      std::chrono::steady_clock::now().time_since_epoch().count()));
  char text[40];
  std::snprintf(text, sizeof text, "cli-%016llx%08llx", static_cast<unsigned long long>(bits()),
                static_cast<unsigned long long>(bits() & 0xffffffffu));
  return text;
}

// Output file / stdout plus a point writer for `options` (none: no writer).
class JobOutput {
 public:
  // Rows by point index from `first_index` unless options.order is "arrival".
  CliStatus Open(const JobOutputOptions& options, const ConnectionOptions& connection,
                 uint64_t first_index = 0) {
    if (options.format == "none") return Success();
    PointWriterOptions writing{options.columns, {}};
    if (options.format == "csv") {
      auto units = ParameterUnits(connection);
      if (!units.ok()) return units.error();
      writing.units = std::move(*units);
    }
    if (!options.output.empty()) {
      file_.open(options.output);
      if (!file_) return InputError("cannot write '" + options.output + "'");
    }
    auto writer =
        MakePointWriter(options.format, options.output.empty() ? std::cout : file_, writing);
    if (!writer.ok()) return writer.error();
    writer_ = options.order == "arrival" ? std::move(*writer)
                                         : InIndexOrder(std::move(*writer), first_index);
    path_ = options.output;
    return Success();
  }
  // Flushed per point: people follow a watched job with tail -f.
  void Write(const v1::PointResult& point) {
    if (!writer_) return;
    writer_->Write(point);
    (path_.empty() ? std::cout : file_).flush();
  }
  CliStatus Close() {
    if (writer_) writer_->Finish();
    if (!path_.empty()) {
      file_.close();
      if (!file_) return InputError("error writing '" + path_ + "'");
    }
    return Success();
  }

 private:
  std::ofstream file_;
  std::string path_;
  std::unique_ptr<PointWriter> writer_;
};

// A channel and a JobService stub on it.
struct JobClient {
  std::shared_ptr<grpc::Channel> channel;
  std::unique_ptr<v1::JobService::Stub> stub;
};

CliResult<JobClient> Connect(const ConnectionOptions& connection) {
  auto channel = CreateChannel(connection);
  if (!channel.ok()) return channel.error();
  return JobClient{*channel, v1::JobService::NewStub(*channel)};
}

// One unary JobService call with the default deadline; errors name `method`.
template <typename Request, typename Response>
CliStatus Call(v1::JobService::Stub& stub,
               grpc::Status (v1::JobService::Stub::*rpc)(grpc::ClientContext*, const Request&,
                                                         Response*),
               const char* method, const ConnectionOptions& connection, const Request& request,
               Response* response) {
  grpc::ClientContext context;
  ApplyDeadline(&context, connection, kDefaultUnaryDeadlineS);
  if (grpc::Status status = (stub.*rpc)(&context, request, response); !status.ok()) {
    return RpcError(status, method, connection.target);
  }
  return Success();
}

// Connects, sends the request naming `job_id` and hands the Job to `print`.
template <typename Request>
CliStatus OnJob(const ConnectionOptions& connection,
                grpc::Status (v1::JobService::Stub::*rpc)(grpc::ClientContext*, const Request&,
                                                          v1::Job*),
                const char* method, const std::string& job_id,
                const std::function<void(const v1::Job&)>& print) {
  auto jobs = Connect(connection);
  if (!jobs.ok()) return jobs.error();
  Request request;
  request.set_job_id(job_id);
  v1::Job job;
  if (auto done = Call(*jobs->stub, rpc, method, connection, request, &job); !done.ok())
    return done.error();
  print(job);
  return Success();
}

CliStatus Watch(grpc::Channel& channel, v1::JobService::Stub& stub,
                const ConnectionOptions& connection, const JobWatchOptions& options) {
  JobOutput output;
  if (auto opened = output.Open(options.output, connection); !opened.ok()) return opened.error();
  ProgressBar progress(std::cerr, IsTerminal(std::cerr), "job");
  uint64_t from = options.from_index;
  v1::Job job;
  bool contacted = false;  // reconnect only to a server that answered before
  auto last_contact = std::chrono::steady_clock::now();
  while (true) {
    grpc::ClientContext context;
    ApplyDeadline(&context, connection, 0);
    v1::WatchJobRequest request;
    request.set_job_id(options.job_id);
    request.set_from_index(from);
    auto reader = stub.WatchJob(&context, request);
    v1::JobUpdate update;
    while (reader->Read(&update)) {
      contacted = true;
      last_contact = std::chrono::steady_clock::now();
      job = update.job();
      if (update.has_result() && update.result_index() >= from) {
        output.Write(update.result());
        from = update.result_index() + 1;
      }
      if (!options.output.quiet) progress.Update(job.progress().done(), job.progress().total());
    }
    const grpc::Status status = reader->Finish();
    if (status.ok()) break;
    // The job lives on in the server's database: wait for the server (a
    // restart, or another replica of it) and continue from the next result.
    if (status.error_code() == grpc::StatusCode::UNAVAILABLE && contacted) {
      if (!options.output.quiet) {
        progress.Finish();
        std::cerr << "swingplate: lost the connection (" << status.error_message()
                  << "); reconnecting, resuming at result " << from << "\n";
      }
      const double left =
          options.reconnect_s -
          std::chrono::duration<double>(std::chrono::steady_clock::now() - last_contact).count();
      std::this_thread::sleep_for(
          std::chrono::milliseconds(100));  // a draining server answers UNAVAILABLE at once
      if (left > 0 && WaitForServer(channel, left)) continue;
    }
    progress.Finish();
    (void)output.Close();
    return RpcError(status, "WatchJob", connection.target);
  }
  progress.Finish();
  if (auto closed = output.Close(); !closed.ok()) return closed.error();
  if (!Terminal(job.state())) {
    // The stream ends when the job ends; ask for the final state if the last update predates it.
    v1::GetJobRequest request;
    request.set_job_id(options.job_id);
    if (auto got = Call(stub, &v1::JobService::Stub::GetJob, "GetJob", connection, request, &job);
        !got.ok()) {
      return got.error();
    }
  }
  if (!options.output.quiet) {
    std::cerr << "job " << job.job_id() << " " << JobStateName(job.state()) << ", "
              << job.progress().done() << "/" << job.progress().total() << " points\n";
  }
  return JobOutcome(job);
}

}  // namespace

CliStatus JobSubmitCommand(const ConnectionOptions& connection, const JobSubmitOptions& options) {
  v1::SubmitJobRequest request;
  request.set_request_id(options.request_id.empty() ? RandomRequestId() : options.request_id);
  request.set_label(options.label);
  const bool is_sweep = !options.sweep.sweep_file.empty() || !options.sweep.axes.empty() ||
                        !options.sweep.log_axes.empty();
  if (is_sweep) {
    auto spec = BuildSweepSpec(options.sweep);
    if (!spec.ok()) return spec.error();
    *request.mutable_sweep() = *spec;
  } else {
    auto scenario = BuildScenario(options.sweep.base);
    if (!scenario.ok()) return scenario.error();
    *request.mutable_scenario() = *scenario;
  }
  if (!options.history_channels.empty() || options.history_max_samples > 0) {
    for (const auto& c : options.history_channels) request.mutable_history()->add_channels(c);
    request.mutable_history()->set_max_samples(options.history_max_samples);
  }
  auto jobs = Connect(connection);
  if (!jobs.ok()) return jobs.error();
  v1::Job job;
  if (auto sent = Call(*jobs->stub, &v1::JobService::Stub::SubmitJob, "SubmitJob", connection,
                       request, &job);
      !sent.ok()) {
    return sent.error();
  }
  if (options.json) {
    std::cout << ToJson(job, true) << "\n";
  } else {
    std::cout << job.job_id() << "\n";
  }
  std::cout.flush();
  if (!options.watch) return Success();
  JobWatchOptions watch;
  watch.job_id = job.job_id();
  watch.output = options.watch_output;
  watch.reconnect_s = options.reconnect_s;
  return Watch(*jobs->channel, *jobs->stub, connection, watch);
}

CliStatus JobStatusCommand(const ConnectionOptions& connection, const std::string& job_id,
                           bool json) {
  return OnJob(connection, &v1::JobService::Stub::GetJob, "GetJob", job_id,
               [json](const v1::Job& job) {
                 if (json) {
                   std::cout << ToJson(job, true) << "\n";
                 } else {
                   PrintJob(std::cout, job);
                 }
               });
}

CliStatus JobWatchCommand(const ConnectionOptions& connection, const JobWatchOptions& options) {
  auto jobs = Connect(connection);
  if (!jobs.ok()) return jobs.error();
  return Watch(*jobs->channel, *jobs->stub, connection, options);
}

CliStatus JobCancelCommand(const ConnectionOptions& connection, const std::string& job_id,
                           bool json) {
  return OnJob(connection, &v1::JobService::Stub::CancelJob, "CancelJob", job_id,
               [json](const v1::Job& job) {
                 std::cout << (json ? ToJson(job, true)
                                    : "job " + job.job_id() + " " + JobStateName(job.state()))
                           << "\n";
               });
}

CliStatus JobListCommand(const ConnectionOptions& connection, const JobListOptions& options) {
  v1::ListJobsRequest request;
  if (!options.state.empty()) {
    std::string name = "JOB_STATE_" + options.state;
    std::transform(name.begin(), name.end(), name.begin(),
                   [](unsigned char c) { return std::toupper(c); });
    v1::JobState state;
    if (!v1::JobState_Parse(name, &state) || state == v1::JOB_STATE_UNSPECIFIED) {
      return UsageError("--state must be queued, running, succeeded, failed or cancelled, not '" +
                        options.state + "'");
    }
    request.set_state(state);
  }
  request.set_page_size(options.page_size);
  auto jobs = Connect(connection);
  if (!jobs.ok()) return jobs.error();
  if (!options.json) {
    std::printf("%-36s %-10s %15s  %-19s  %s\n", "job", "state", "points", "created (UTC)",
                "label");
  }
  do {
    v1::ListJobsResponse response;
    if (auto listed = Call(*jobs->stub, &v1::JobService::Stub::ListJobs, "ListJobs", connection,
                           request, &response);
        !listed.ok()) {
      return listed.error();
    }
    for (const auto& job : response.jobs()) {
      if (options.json) {
        std::cout << ToJson(job, false) << "\n";
      } else {
        const std::string points =
            std::to_string(job.progress().done()) + "/" + std::to_string(job.progress().total());
        std::printf("%-36s %-10s %15s  %-19s  %s\n", job.job_id().c_str(),
                    JobStateName(job.state()).c_str(), points.c_str(),
                    UtcTime(job.created_unix_s()).c_str(), job.label().c_str());
      }
    }
    request.set_page_token(response.next_page_token());
  } while (!request.page_token().empty());
  std::fflush(stdout);
  return Success();
}

CliStatus JobResultsCommand(const ConnectionOptions& connection, const JobResultsOptions& options) {
  auto jobs = Connect(connection);
  if (!jobs.ok()) return jobs.error();
  JobOutput output;
  if (auto opened = output.Open(options.output, connection, options.start_index); !opened.ok()) {
    return opened.error();
  }
  v1::GetJobResultsRequest request;
  request.set_job_id(options.job_id);
  request.set_start_index(options.start_index);
  uint64_t count = 0;
  v1::Job job;
  while (true) {
    v1::GetJobResultsResponse response;
    if (auto got = Call(*jobs->stub, &v1::JobService::Stub::GetJobResults, "GetJobResults",
                        connection, request, &response);
        !got.ok()) {
      (void)output.Close();
      return got.error();
    }
    job = response.job();
    for (const auto& point : response.results()) output.Write(point);
    count += static_cast<uint64_t>(response.results_size());
    if (response.next_index() == 0 || response.next_index() <= request.start_index()) break;
    request.set_start_index(response.next_index());
  }
  if (auto closed = output.Close(); !closed.ok()) return closed.error();
  if (!options.output.quiet) {
    std::cerr << count << " results of job " << job.job_id() << " (" << JobStateName(job.state())
              << ", " << job.progress().done() << "/" << job.progress().total() << " points)\n";
  }
  return Success();
}

}  // namespace swingplate::cli
