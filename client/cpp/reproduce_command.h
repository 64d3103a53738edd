// `swingplate reproduce`: the paper's figures (paper_figures) computed on the
// server under both presets, as one sweep of explicit scenarios (so it spreads
// over replicas), printed as the same paper-vs-computed table as the local
// swingplate-reproduce; with --out DIR also reproduction.json,
// reproduction.md and figure4.csv.
//
// Thread safety: a command; call from main().
#pragma once

#include <string>

#include "channel_factory.h"
#include "cli_result.h"

namespace swingplate::cli {

struct ReproduceOptions {
  int points = 25;      // Figure 4: c = 5e7..6.5e8 in 2.5e7 steps
  std::string out_dir;  // empty = print only
  int parallel_calls = 4;
  int max_attempts = 4;
  bool quiet = false;
};

CliStatus ReproduceCommand(const ConnectionOptions& connection, const ReproduceOptions& options);

}  // namespace swingplate::cli
