// Simulate: one scenario streamed as StreamHeader, SampleBatch / Event
// messages, Summary (service.proto).
//
// Production: the solver runs on a worker (WorkerPool) and its SampleSink packs
// the selected, decimated channels into batches of `batch_size` samples that go
// to the call's StreamOutlet (bounded queue, one write in flight). When the
// queue is full the sink waits up to ServiceEnvironment::park_after for the
// reader; if the reader is stalled the run is abandoned (ShouldStop), the
// worker returns to the pool, and once the reader drains the queue the run is
// restarted from t = 0 and every sample already sent is skipped
// (recompute-and-skip: the solver is deterministic, so the continuation is
// bit-identical; bounded, see "Slow readers" below). resume_from_sample uses
// the same skipping.
//
// A batch leaves when it holds `batch_size` samples or when its oldest
// sample has waited max_batch_latency_s of wall time (default 0.05 s; checked
// between steps with a coarse clock, see coarse_clock.h), whichever is first:
// a fast run sends full batches, a slow one shows its samples at once. Only
// the batch boundaries depend on the clock, never the samples or their
// indices, so resume and parks stay bit-identical.
//
// Events (include_events) follow the batch that reaches their step (its last
// sample's step >= the event's; SampleBatch.events_following counts them);
// events past the last sample precede the summary. On resume from sample R
// only events after step k are sent: a client that resumes from the end
// of its last complete batch (with its events) gets every event exactly once.
//
// Slow readers: a stream parks (frees its worker, recomputes from t = 0 on
// resume) at most ServiceEnvironment::max_stream_restarts times, so a slow
// reader costs at most 1 + that many runs of CPU; after them the run waits
// for the reader on its worker, and a reader that takes nothing for
// stream_stall_timeout ends the stream with RESOURCE_EXHAUSTED naming the
// resume point. Streams hold one of the server's max_concurrent_streams slots
// (stream_slots.h).
//
// With max_samples the effective
// decimation needs the run's sample count: for RK4 with a final time it is
// known before the run (FixedStepRunSamples, solver/work_bound.h), and so it
// is when the RK4 bound already keeps within max_samples; otherwise
// (semicycle stops that may need a raise, DP45) a silent counting run
// precedes the stream.
//
// Thread safety: Start() is called from the gRPC handler; the call's state is
// then touched by one worker task at a time.
#pragma once

#include <grpcpp/grpcpp.h>

#include "service/service_environment.h"
#include "swingplate/v1/service.pb.h"

namespace swingplate::service {

grpc::ServerWriteReactor<v1::SimulateResponse>* StartSimulate(grpc::CallbackServerContext* context,
                                                              const v1::SimulateRequest& request,
                                                              const ServiceEnvironment& env);

}  // namespace swingplate::service
