// Sweep plan: splits a SweepSpec into chunks, each itself a SweepSpec that
// covers a contiguous range of the sweep's point indices. Each chunk runs as
// its own RunSweep call, and a call runs on one server, so chunks are what lets
// round-robin load balancing spread a sweep over replicas (and what a client
// retries on another replica when one dies).
//
// Point order is the server's: Cartesian with the last axis fastest, zip by
// position, or the explicit scenario list. A chunk fixes the leading axes to
// single values, takes a contiguous slice of one axis and keeps the remaining
// axes whole; the server's point i of a chunk is point first_index + i of the
// sweep.
//
// Thread safety: pure functions.
#pragma once

#include <cstdint>
#include <vector>

#include "cli_result.h"
#include "swingplate/v1/service.pb.h"

namespace swingplate::cli {

struct SweepChunk {
  v1::SweepSpec spec;
  uint64_t first_index = 0;
  uint64_t count = 0;
};

CliResult<uint64_t> CountPoints(const v1::SweepSpec& spec);

// The values of an axis in order (lists as given, spacings computed as the
// server computes them: with f = i / (count - 1), linear start + f (stop - start)
// rounded once (a fused multiply-add), log start (stop / start)^f, and the last
// value exactly stop), so that chunks that send a slice as a list run bit for
// bit the same points.
std::vector<double> AxisValues(const v1::Axis& axis);

// Chunks of at most `max_points` points (>= 1) covering [0, CountPoints) in order.
CliResult<std::vector<SweepChunk>> SplitSweep(const v1::SweepSpec& spec, uint64_t max_points);

}  // namespace swingplate::cli
