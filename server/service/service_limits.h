// ServiceLimits: the server's per-call limits (flags of swingplate-server),
// reported in ModelInfo.limits and enforced by every handler with
// RESOURCE_EXHAUSTED naming the limit (see rpc_errors.h).
//
// Thread safety: a plain value, copied into each service at construction.
#pragma once

#include <grpcpp/support/status.h>

#include <cstdint>
#include <string_view>

#include "solver/scenario.h"
#include "swingplate/v1/service.pb.h"

namespace swingplate::service {

// Memory per worker (a stated bound, checked by a test against a real server
// and used to size the Kubernetes memory limit, docker/README.md): a run keeps
// 41 bytes per step of summary series (5 doubles and a flag, solver/
// simulation.cc) and copies one 8-byte series when a vector grows, so one
// worker holds at most kRunBytesPerStep x max_samples_per_call plus
// kWorkerOverheadBytes (a point's history, at most 16 MiB of doubles growing
// by doubling, one response message of max_message_bytes and its copy). At
// the default limit: 0.56 GB + 48 MiB per worker (measured: 48 bytes per
// step, RK4 and DP45 runs at the limit side by side).
inline constexpr uint64_t kRunBytesPerStep = 56;
inline constexpr uint64_t kWorkerOverheadBytes = uint64_t{48} << 20;

struct ServiceLimits {
  // Samples one call may send (Simulate; summed over the points of a sweep or
  // job with histories) and steps one scenario may compute (a step computes one
  // sample).
  uint64_t max_samples_per_call = 10'000'000;
  // final_time_s (STOP_FINAL_TIME) or max_time_s (semicycle stops) of any scenario.
  double max_simulated_time_s = 200.0;
  uint64_t max_sweep_points = 100'000;
  // Jobs queued or running at once; SubmitJob beyond it is refused.
  uint32_t max_concurrent_jobs = 16;
  // Largest message the server sends or accepts (gRPC's default receive limit).
  uint64_t max_message_bytes = 4u << 20;
  // Solver runs of one Evaluate call, counting 2 perturbed runs per
  // sensitivity parameter and scenario.
  uint32_t max_scenarios_per_evaluate = 1000;
  // Server-streaming calls (Simulate, RunSweep, WatchJob) open at once; each
  // holds a queue of at most a few batches (service/stream_slots.h).
  uint32_t max_concurrent_streams = 64;
  // Bytes one job may store (its results with their histories, by the bound
  // of job_cost.h at SubmitJob, and as they are written), and all jobs in the
  // job database together (what it holds plus what running jobs may add).
  uint64_t max_job_bytes = uint64_t{2} << 30;
  uint64_t max_stored_job_bytes = uint64_t{8} << 30;
  // Running time of one job (across restarts); a job over it ends FAILED,
  // its finished points kept.
  double max_job_wall_s = 86400.0;

  v1::Limits ToMessage() const;
};

// The longest simulated time of a run: final_time (STOP_FINAL_TIME) or the
// semicycle stops' max_time.
double SimulatedTimeBound(const Scenario& scenario);
// Steps the run computes, saturating (no out-of-range conversion for
// step_s = 1e-300): RK4 the solver's worst case (solver/work_bound.h: at most
// its step budget); DP45 at least T / max_step (its steps are known only by
// taking them: ApplyRunLimits caps its budget instead).
uint64_t StepCountBound(const Scenario& scenario);

// The limits one scenario's run gets, applied to the resolved scenario before
// it runs (every Simulate, Evaluate run, sweep and job point):
// - RESOURCE_EXHAUSTED when it simulates over max_simulated_time_s or must
//   compute more than max_samples_per_call steps (RK4: known exactly; DP45:
//   T / max_step already over it); `where` names the scenario in the message
//   ("scenario", "scenarios[3]");
// - otherwise DP45's step budget solver.max_step_attempts is lowered to
//   max_samples_per_call, so an adaptive run that would take more steps ends
//   RUN_STATUS_STEP_LIMIT at the limit instead of running on (its summary
//   series hold about 50 bytes per step: the limit bounds a worker's memory).
grpc::Status ApplyRunLimits(Scenario* scenario, const ServiceLimits& limits,
                            std::string_view where);

}  // namespace swingplate::service
