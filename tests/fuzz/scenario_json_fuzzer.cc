// libFuzzer target: a Scenario in the proto3 JSON mapping (the CLI's and the
// clients' file format, convert::ScenarioFromJson) through resolution,
// validation and a very short run (scenario_exercise.h).
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "convert/scenario_conversion.h"
#include "fuzz_support.h"
#include "scenario_exercise.h"

SWINGPLATE_FUZZ_QUIET_PROTOBUF()

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view json(reinterpret_cast<const char*>(data), size);
  swingplate::Result<swingplate::v1::Scenario> message =
      swingplate::convert::ScenarioFromJson(json);
  if (!message.ok()) {
    FUZZ_CHECK(message.status().code() == swingplate::StatusCode::kInvalidArgument);
    return 0;
  }
  swingplate::fuzz::ExerciseScenario(*message);
  return 0;
}
