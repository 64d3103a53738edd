// EvaluateCost: what an Evaluate request will cost, by arithmetic on its
// counts and string lengths alone, before anything is resolved, allocated or
// run (issue 9.1: 499 sensitivity parameters x 8,000 outputs, a 62 KB
// request, used to plan 4 million derivatives and build the response before
// its size was checked; the server's memory grew 18,000-fold).
//
// - runs: scenarios x (1 + 2 x sensitivity parameters) (evaluate_call.h);
// - sensitivities: scenarios x parameters x outputs entries of the response;
// - response_bytes: a lower bound of the serialized EvaluateResponse: per
//   scenario the result's framing and label (not the summary's numbers), per
//   sensitivity its output and parameter names and the derivative (lengths
//   counted as one byte each; a derivative of exactly 0 would be sent in 9
//   bytes less: proto3 omits it).
// All sums and products saturate at UINT64_MAX.
//
// Thread safety: pure functions.
#pragma once

#include <grpcpp/support/status.h>

#include <cstdint>

#include "service/service_limits.h"
#include "swingplate/v1/service.pb.h"

namespace swingplate::service {

struct EvaluateCost {
  uint64_t runs = 0;
  uint64_t sensitivities = 0;
  uint64_t response_bytes = 0;
};

EvaluateCost EstimateEvaluateCost(const v1::EvaluateRequest& request);

// RESOURCE_EXHAUSTED naming the limit when the runs exceed
// max_scenarios_per_evaluate or the response bytes max_message_bytes.
grpc::Status CheckEvaluateCost(const v1::EvaluateRequest& request, const ServiceLimits& limits);

}  // namespace swingplate::service
