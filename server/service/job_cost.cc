#include "service/job_cost.h"

#include <algorithm>
#include <limits>
#include <string>

#include "convert/scenario_conversion.h"
#include "service/rpc_errors.h"
#include "solver/work_bound.h"

namespace swingplate::service {
namespace {

constexpr uint64_t kUnbounded = std::numeric_limits<uint64_t>::max();

// 8 C: the bytes of one history sample.
uint64_t SampleBytes(const PointOptions& options) {
  return sizeof(double) * std::max<uint64_t>(1, options.layout.channels.size());
}

// The history samples any one point can store (the terms of S_i that do not
// depend on the point).
uint64_t PointSampleCap(const PointOptions& options) {
  if (!options.history) return 0;
  const uint64_t message = options.limits.max_message_bytes > kPointOverheadBytes
                               ? options.limits.max_message_bytes - kPointOverheadBytes
                               : 0;
  uint64_t cap = message / SampleBytes(options);
  if (options.layout.max_samples > 0) cap = std::min(cap, options.layout.max_samples);
  return cap;
}

JobCost Total(uint64_t points, uint64_t counted, uint64_t samples, const PointOptions& options,
              const v1::SubmitJobRequest& request) {
  JobCost cost;
  cost.points = points;
  cost.counted = counted;
  cost.samples = samples;
  cost.bytes = SaturatingAdd(SaturatingMultiply(points, kPointOverheadBytes),
                             SaturatingMultiply(samples, SampleBytes(options)));
  cost.bytes = SaturatingAdd(cost.bytes, request.ByteSizeLong());
  return cost;
}

// "over 40 points", or "in the first 500 of 100000 points" for a partial sum.
std::string Over(const JobCost& cost) {
  if (cost.counted == cost.points) return "over " + std::to_string(cost.points) + " points";
  return "in the first " + std::to_string(cost.counted) + " of " + std::to_string(cost.points) +
         " points";
}

}  // namespace

JobCost BoundJobCost(const v1::SubmitJobRequest& request, const SweepPlan& plan,
                     const PointOptions& options) {
  const uint64_t cap = PointSampleCap(options);
  if (cap == 0) return Total(plan.size(), plan.size(), 0, options, request);
  // Point by point (the cap alone would refuse long sweeps of short runs),
  // until the sum is over the sample limit.
  uint64_t samples = 0, counted = 0;
  while (counted < plan.size()) {
    const uint64_t i = plan.first() + counted++;  // sweep indices
    Result<Scenario> scenario = convert::ResolveScenario(plan.PointScenario(i, nullptr));
    // Points were validated before; an unresolvable one counts at the cap.
    const bool runs = scenario.ok() && ApplyRunLimits(&*scenario, options.limits, "").ok();
    const uint64_t run =
        runs ? DecimatedCount(WorstCaseWork(*scenario).samples, options.layout.decimation)
             : kUnbounded;
    samples = SaturatingAdd(samples, std::min(cap, run));
    if (samples > options.limits.max_samples_per_call) break;
  }
  return Total(plan.size(), counted, samples, options, request);
}

grpc::Status CheckJobCost(const JobCost& cost, const ServiceLimits& limits) {
  if (cost.samples > limits.max_samples_per_call) {
    return ResourceExhausted("max_samples_per_call",
                             "the job's histories may take up to " + std::to_string(cost.samples) +
                                 " samples " + Over(cost) + ", limit " +
                                 std::to_string(limits.max_samples_per_call) +
                                 "; set history.max_samples, fewer channels or fewer points");
  }
  if (cost.bytes > limits.max_job_bytes) {
    return ResourceExhausted(
        "max_job_bytes", "the job may store up to " + std::to_string(cost.bytes) + " bytes over " +
                             std::to_string(cost.points) + " points, limit " +
                             std::to_string(limits.max_job_bytes) +
                             "; set history.max_samples, fewer channels or fewer points");
  }
  return grpc::Status::OK;
}

}  // namespace swingplate::service
