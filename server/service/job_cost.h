// JobCost: what a job can store at most, by arithmetic on its request, before
// anything is stored or run (issue 9.1, "cost before work"). SubmitJob refuses
// a job whose bound is over a limit with RESOURCE_EXHAUSTED naming it:
// - its histories count against max_samples_per_call, as a RunSweep's do;
// - its stored bytes against max_job_bytes, and together with what the
//   database holds and what running jobs may still add, max_stored_job_bytes.
//
// The bound of point i with a history of C channels and decimation k:
//   samples S_i = min(history.max_samples (when set),
//                     DecimatedCount(WorstCaseWork(point i).samples, k),
//                     (max_message_bytes - kPointOverheadBytes) / (8 C))
// (the last because a point whose history would not fit in one message fails
// the job instead of being stored, point_runner.h); without a history S_i = 0.
// Bytes: kPointOverheadBytes + 8 C S_i per point, plus the request. Sums
// saturate (solver/work_bound.h), so no request overflows them. The stored
// bytes are counted again as they are written (job_manager.h): a job whose
// summaries take more than the overhead allows fails at max_job_bytes.
//
// Thread safety: pure functions.
#pragma once

#include <grpcpp/support/status.h>

#include <cstdint>

#include "service/point_runner.h"
#include "service/sweep_plan.h"
#include "swingplate/v1/service.pb.h"

namespace swingplate::service {

struct JobCost {
  uint64_t points = 0;
  // History samples of the first `counted` points, at most: all points, or
  // fewer when the sum passed max_samples_per_call before the last.
  uint64_t samples = 0;
  uint64_t counted = 0;
  uint64_t bytes = 0;  // stored bytes (results, job and request), at most
};

// The bound of `request`, whose plan and options were built from it. With a
// history it resolves each point (as ValidatePoints does), and stops once the
// samples are over max_samples_per_call.
JobCost BoundJobCost(const v1::SubmitJobRequest& request, const SweepPlan& plan,
                     const PointOptions& options);

// RESOURCE_EXHAUSTED max_samples_per_call or max_job_bytes when `cost` is over it.
grpc::Status CheckJobCost(const JobCost& cost, const ServiceLimits& limits);

}  // namespace swingplate::service
