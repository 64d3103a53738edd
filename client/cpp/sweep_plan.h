// Sweep plan: splits a sweep into chunks of consecutive point indices. Each
// chunk runs as its own RunSweep call with the whole SweepSpec and a
// PointRange (service.proto), and a call runs on one server, so chunks are
// what lets round-robin load balancing spread a sweep over replicas (and what
// a client retries on another replica when one dies). The server is the only
// place that turns a SweepSpec into points and parameter values: a chunk runs
// bit for bit the points of the whole sweep, and reports them with their
// indices in the whole sweep.
//
// The server's max_sweep_points limits one call, i.e. one chunk: a sweep sent
// in chunks of at most that many points may be larger (the intended contract:
// the limit bounds the cost of a call, and a client pays for a larger sweep
// with more calls).
//
// Thread safety: pure functions.
#pragma once

#include <cstdint>
#include <vector>

#include "cli_result.h"
#include "swingplate/v1/service.pb.h"

namespace swingplate::cli {

struct SweepChunk {
  uint64_t first_index = 0;
  uint64_t count = 0;
};

// The sweep's number of points (an error beyond 2^64 - 1).
CliResult<uint64_t> CountPoints(const v1::SweepSpec& spec);

// Chunks of at most `max_points` points (>= 1) covering [0, total) in order.
std::vector<SweepChunk> SplitSweep(uint64_t total, uint64_t max_points);

}  // namespace swingplate::cli
