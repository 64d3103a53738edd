// `swingplate jobs ...`: the JobService. A job outlives the connection, so
// `submit` prints the job id (stdout, for scripts) and returns; `watch`
// follows progress and results and, when the connection drops, reconnects and
// resumes with from_index (no result lost or repeated); `results` pages
// through GetJobResults.
//
// Jobs live in one server's database: use a single-server target for jobs
// (a round-robin target would ask a replica that does not know the job).
//
// Thread safety: commands; call from main().
#pragma once

#include <cstdint>
#include <string>

#include "channel_factory.h"
#include "cli_result.h"
#include "sweep_input.h"

namespace swingplate::cli {

struct JobOutputOptions {
  std::string format = "table";  // csv, jsonl, table, or none (watch: progress only)
  std::string output;            // file; empty = stdout
  bool quiet = false;
  std::vector<std::string> columns;  // csv summary columns; empty = all
  std::string order = "index";       // rows by point index, or "arrival" (watch)
};

struct JobSubmitOptions {
  SweepFlags sweep;        // a sweep if it has axes or a file, else one scenario (sweep.base)
  std::string request_id;  // empty = a random id
  std::string label;
  std::vector<std::string> history_channels;
  uint64_t history_max_samples = 0;
  bool json = false;
  bool watch = false;  // follow the job after submitting it
  JobOutputOptions watch_output;
  double reconnect_s = 60;
};

struct JobWatchOptions {
  std::string job_id;
  uint64_t from_index = 0;
  JobOutputOptions output;
  double reconnect_s = 60;  // after a dropped connection, wait this long for the server
};

struct JobListOptions {
  std::string state;  // queued, running, succeeded, failed, cancelled; empty = all
  uint32_t page_size = 0;
  bool json = false;
};

struct JobResultsOptions {
  std::string job_id;
  uint64_t start_index = 0;
  JobOutputOptions output;
};

CliStatus JobSubmitCommand(const ConnectionOptions& connection, const JobSubmitOptions& options);
CliStatus JobStatusCommand(const ConnectionOptions& connection, const std::string& job_id,
                           bool json);
CliStatus JobWatchCommand(const ConnectionOptions& connection, const JobWatchOptions& options);
CliStatus JobCancelCommand(const ConnectionOptions& connection, const std::string& job_id,
                           bool json);
CliStatus JobListCommand(const ConnectionOptions& connection, const JobListOptions& options);
CliStatus JobResultsCommand(const ConnectionOptions& connection, const JobResultsOptions& options);

}  // namespace swingplate::cli
