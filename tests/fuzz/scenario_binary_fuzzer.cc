// libFuzzer target: a Scenario in the protobuf wire format (what a gRPC
// request carries) through resolution, validation and a very short run
// (scenario_exercise.h).
#include <cstddef>
#include <cstdint>

#include "fuzz_support.h"
#include "scenario_exercise.h"

SWINGPLATE_FUZZ_QUIET_PROTOBUF()

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  swingplate::v1::Scenario message;
  if (!message.ParseFromArray(data, static_cast<int>(size))) return 0;
  swingplate::fuzz::ExerciseScenario(message);
  return 0;
}
