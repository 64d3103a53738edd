// `swingplate run`: one scenario through Simulate. Prints the summary (a
// table, or JSON with --json) and writes the streamed history as CSV with
// --history FILE. A stream that breaks with UNAVAILABLE is resumed from the
// next sample (resume_from_sample) once a server is reachable again, so the
// CSV has every sample exactly once.
//
// Thread safety: a command; call from main().
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "channel_factory.h"
#include "cli_result.h"
#include "scenario_input.h"

namespace swingplate::cli {

struct RunOptions {
  ScenarioFlags scenario;
  bool json = false;
  bool dry_run = false;               // print the request's scenario as JSON, call nothing
  std::string history_file;           // CSV; empty = no history
  std::vector<std::string> channels;  // empty = all
  uint32_t decimation = 0;
  uint64_t max_samples = 0;
  uint32_t batch_size = 0;
  bool events = false;
  double reconnect_s = 30;  // after a dropped stream, wait this long for a server
};

CliStatus RunScenarioCommand(const ConnectionOptions& connection, const RunOptions& options);

}  // namespace swingplate::cli
