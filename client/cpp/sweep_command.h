// `swingplate sweep`: a sweep from axis flags or a JSON SweepSpec, run as
// concurrent chunked RunSweep calls (sweep_runner), one row per point in
// index order as CSV, JSON Lines or a table, with a progress bar on stderr.
//
// Thread safety: a command; call from main().
#pragma once

#include <string>

#include "channel_factory.h"
#include "cli_result.h"
#include "sweep_input.h"
#include "sweep_runner.h"

namespace swingplate::cli {

struct SweepOptions {
  SweepFlags sweep;
  SweepRunOptions run;
  std::string format = "csv";
  std::string output;                // file; empty = stdout
  bool quiet = false;                // no progress
  bool dry_run = false;              // print the SweepSpec and its chunk plan, call nothing
  std::vector<std::string> columns;  // csv summary columns; empty = all
};

CliStatus SweepCommand(const ConnectionOptions& connection, const SweepOptions& options);

}  // namespace swingplate::cli
