// Sweep runner: runs a sweep as several concurrent RunSweep calls (one per
// chunk of the sweep plan), so that a round-robin channel spreads the work
// over every server replica. A chunk whose call fails with UNAVAILABLE (a
// replica died or is draining) is run again, on whichever replica the
// balancer picks; points already received are not reported twice.
//
// Thread safety: RunSweepInChunks blocks until the sweep ends; it calls
// `on_point` and `on_progress` from its worker threads, one call at a time
// (serialized by an internal lock), never concurrently.
#pragma once

#include <grpcpp/grpcpp.h>

#include <cstdint>
#include <functional>
#include <memory>

#include "channel_factory.h"
#include "cli_result.h"
#include "swingplate/v1/service.grpc.pb.h"

namespace swingplate::cli {

struct SweepRunOptions {
  uint64_t chunk_points = 0;  // points per call; 0 = about total / (4 * parallel_calls)
  int parallel_calls = 4;     // calls in flight
  int max_attempts = 4;       // per chunk, on UNAVAILABLE
  v1::HistoryOptions history;
};

// Points carry their index in the whole sweep.
using PointCallback = std::function<void(const v1::PointResult& point)>;
using ProgressCallback = std::function<void(uint64_t done, uint64_t total)>;

// Returns the number of points.
CliResult<uint64_t> RunSweepInChunks(const std::shared_ptr<grpc::Channel>& channel,
                                     const ConnectionOptions& connection, const v1::SweepSpec& spec,
                                     const SweepRunOptions& options, const PointCallback& on_point,
                                     const ProgressCallback& on_progress);

}  // namespace swingplate::cli
