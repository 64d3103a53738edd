// ServiceEnvironment: what every handler shares: the worker pool, the limits
// and the streaming tunables. Owned by the server (server.h), outlives all calls.
//
// Three pools: `pool` (one thread per core) runs the solves; `control` (one
// thread) runs short non-solve work that must not wait behind long solves in
// the FIFO: job submission (validation, store writes) and job-watch reads;
// `writer` (one thread) starts the stream writes that producers initiate, so
// serialization and socket syscalls overlap with the solves.
//
// Thread safety: read-only after construction (the pool is itself thread-safe).
#pragma once

#include <chrono>
#include <cstddef>

#include "service/service_limits.h"
#include "service/worker_pool.h"

namespace swingplate::service {

class Authenticator;
class HealthService;
class StreamSlots;

struct ServiceEnvironment {
  WorkerPool* pool = nullptr;
  // grpc.health.v1 statuses (thread-safe): a service whose health depends on
  // more than the server running (the job service on its store) sets its
  // name, e.g. health->SetServing(kJobServiceName, false) (server.h).
  HealthService* health = nullptr;
  // Who is calling (authenticator.h; thread-safe, never null while serving):
  // every handler asks it first.
  const Authenticator* auth = nullptr;
  WorkerPool* control = nullptr;
  WorkerPool* writer = nullptr;
  ServiceLimits limits;
  // Messages a stream may queue ahead of its reader (plus a forced tail of at
  // most a few): memory per stream <= this many batches.
  size_t stream_queue_messages = 8;
  // A producer waiting this long for a stalled reader parks (frees its worker)
  // and is resumed by recompute-and-skip once the reader drains the queue.
  std::chrono::milliseconds park_after{100};
  // Parks per Simulate stream: each resume recomputes from t = 0, so a slow
  // reader costs at most 1 + this many runs of CPU. After them the run waits
  // for its reader on its worker, at most `stream_stall_timeout` for each
  // message, then the stream fails with RESOURCE_EXHAUSTED.
  uint32_t max_stream_restarts = 2;
  std::chrono::milliseconds stream_stall_timeout{30'000};
  // Open server-streaming calls (ServiceLimits::max_concurrent_streams);
  // null: no cap (owned by the server).
  StreamSlots* streams = nullptr;
};

}  // namespace swingplate::service
