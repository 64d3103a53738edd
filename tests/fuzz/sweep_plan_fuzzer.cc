// libFuzzer target: a SweepSpec in the protobuf wire format (RunSweep and
// SubmitJob requests carry one) through the sweep plan
// (service/sweep_plan.h): Build, every point's scenario, ValidatePoints.
// The limit on points is small so that one input stays cheap; Build must
// refuse a larger sweep by arithmetic, before expanding it (a 2^32 - 1
// count must not allocate).
// Properties: a built plan has 1..limit points; point i carries one value
// per axis field, and that value is what the point's scenario holds.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "convert/field_paths.h"
#include "fuzz_support.h"
#include "service/sweep_plan.h"

namespace swingplate::fuzz {
namespace {

constexpr uint64_t kMaxPoints = 64;

bool SameNumber(double a, double b) { return a == b || (std::isnan(a) && std::isnan(b)); }

void CheckPoints(const service::SweepPlan& plan) {
  std::vector<v1::AxisValue> parameters;
  for (uint64_t i = 0; i < plan.size(); ++i) {
    const v1::Scenario point = plan.PointScenario(i, &parameters);
    FUZZ_CHECK(parameters.size() == plan.fields().size());
    for (size_t a = 0; a < parameters.size(); ++a) {
      FUZZ_CHECK(parameters[a].field() == plan.fields()[a]);
      Result<double> value = convert::GetScenarioNumber(point, parameters[a].field());
      FUZZ_CHECK(value.ok());
      FUZZ_CHECK(SameNumber(*value, parameters[a].value()));
    }
  }
}

}  // namespace
}  // namespace swingplate::fuzz

SWINGPLATE_FUZZ_QUIET_PROTOBUF()

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace swingplate;
  v1::SweepSpec spec;
  if (!spec.ParseFromArray(data, static_cast<int>(size))) return 0;
  service::ServiceLimits limits;
  limits.max_sweep_points = fuzz::kMaxPoints;
  service::SweepPlan plan;
  const grpc::Status built = service::SweepPlan::Build(spec, "sweep", limits, &plan);
  if (!built.ok()) {
    FUZZ_CHECK(built.error_code() == grpc::StatusCode::INVALID_ARGUMENT ||
               built.error_code() == grpc::StatusCode::RESOURCE_EXHAUSTED);
    FUZZ_CHECK(!built.error_message().empty());
    return 0;
  }
  FUZZ_CHECK(plan.size() >= 1 && plan.size() <= fuzz::kMaxPoints);
  const grpc::Status valid = plan.ValidatePoints(limits);
  FUZZ_CHECK(valid.ok() || valid.error_code() == grpc::StatusCode::INVALID_ARGUMENT ||
             valid.error_code() == grpc::StatusCode::RESOURCE_EXHAUSTED);
  // Points hold their axis values when the plan's points are valid (an axis
  // value an integer field cannot take, a fraction, is refused here instead).
  if (valid.ok()) fuzz::CheckPoints(plan);
  return 0;
}
