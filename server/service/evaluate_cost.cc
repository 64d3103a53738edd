#include "service/evaluate_cost.h"

#include <string>

#include "service/rpc_errors.h"
#include "solver/work_bound.h"

namespace swingplate::service {
namespace {

uint64_t VarintBytes(uint64_t value) {
  uint64_t bytes = 1;
  while (value >= 0x80) {
    value >>= 7;
    ++bytes;
  }
  return bytes;
}

// A string field with a one-byte tag: tag, length, bytes.
uint64_t StringFieldBytes(uint64_t length) { return 1 + VarintBytes(length) + length; }

template <typename Strings>
uint64_t SumOfStringFields(const Strings& strings) {
  uint64_t sum = 0;
  for (const std::string& s : strings) sum = SaturatingAdd(sum, StringFieldBytes(s.size()));
  return sum;
}

// A Sensitivity in EvaluateResult.sensitivities without its names: the
// field's tag, the message length (at least one byte), the derivative and
// the step (tag + 8 bytes each) and the status (tag + 1 byte; never 0). The
// message of a failed derivative is not counted (the response is measured
// again before it is sent).
constexpr uint64_t kSensitivityFixedBytes = 1 + 1 + 9 + 9 + 2;
// An EvaluateResult in EvaluateResponse.results and its Summary in it: tags
// and lengths (at least one byte each).
constexpr uint64_t kResultFixedBytes = 2 + 2;

}  // namespace

EvaluateCost EstimateEvaluateCost(const v1::EvaluateRequest& request) {
  const v1::SensitivityRequest& sens = request.sensitivity();
  const uint64_t n = static_cast<uint64_t>(request.scenarios_size());
  const uint64_t p = static_cast<uint64_t>(sens.parameters_size());
  const uint64_t o = static_cast<uint64_t>(sens.outputs_size());
  EvaluateCost cost;
  cost.runs = SaturatingMultiply(n, SaturatingAdd(1, SaturatingMultiply(2, p)));
  const uint64_t per_scenario_entries = SaturatingMultiply(p, o);
  cost.sensitivities = SaturatingMultiply(n, per_scenario_entries);
  // One scenario's sensitivities: every output name once per parameter and
  // every parameter name once per output.
  const uint64_t sensitivity_bytes =
      SaturatingAdd(SaturatingMultiply(per_scenario_entries, kSensitivityFixedBytes),
                    SaturatingAdd(SaturatingMultiply(p, SumOfStringFields(sens.outputs())),
                                  SaturatingMultiply(o, SumOfStringFields(sens.parameters()))));
  uint64_t bytes = SaturatingMultiply(n, SaturatingAdd(kResultFixedBytes, sensitivity_bytes));
  for (const v1::Scenario& s : request.scenarios()) {  // Summary.label (proto3 omits "")
    if (!s.label().empty()) bytes = SaturatingAdd(bytes, StringFieldBytes(s.label().size()));
  }
  cost.response_bytes = bytes;
  return cost;
}

grpc::Status CheckEvaluateCost(const v1::EvaluateRequest& request, const ServiceLimits& limits) {
  const EvaluateCost cost = EstimateEvaluateCost(request);
  if (cost.runs > limits.max_scenarios_per_evaluate) {
    return ResourceExhausted("max_scenarios_per_evaluate",
                             std::to_string(request.scenarios_size()) + " scenarios x (1 + 2 x " +
                                 std::to_string(request.sensitivity().parameters_size()) +
                                 " sensitivity parameters) = " + std::to_string(cost.runs) +
                                 " runs exceed the limit of " +
                                 std::to_string(limits.max_scenarios_per_evaluate) +
                                 " runs per call");
  }
  if (cost.response_bytes > limits.max_message_bytes) {
    return ResourceExhausted(
        "max_message_bytes",
        "the response would take at least " + std::to_string(cost.response_bytes) + " bytes (" +
            std::to_string(cost.sensitivities) + " sensitivities: scenarios x parameters x " +
            "outputs), limit " + std::to_string(limits.max_message_bytes) +
            "; ask for fewer outputs or parameters per call");
  }
  return grpc::Status::OK;
}

}  // namespace swingplate::service
