// ParameterSpecs (internal to server/convert): one row per numeric Scenario
// field: unit, the static valid range and a description. The same table feeds
// ModelInfo (what the API advertises) and the message-level range checks of
// ResolveScenario (what it enforces), so the two cannot drift apart. Rules that
// involve several fields (d_k <= l_k, b1 - Db > 0, the 10 % limit on L1) stay
// in the solver's ValidateScenario and are named in the descriptions.
//
// Thread safety: the table is built once (function-local static) and immutable.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "status/status.h"

namespace swingplate::convert {

struct ParameterSpec {
  std::string path;  // canonical scenario field path
  std::string unit;  // SI ("1" for dimensionless); "deg" for _deg fields
  double min;        // -inf when unbounded
  double max;        // +inf when unbounded
  bool min_exclusive;
  bool max_exclusive;
  bool integer;  // uint32 / uint64 fields
  std::string description;
};

// Every numeric field of v1::Scenario, in proto declaration order.
const std::vector<ParameterSpec>& ScenarioParameterSpecs();

// nullptr when `path` is not in the table.
const ParameterSpec* FindParameterSpec(std::string_view path);

// InvalidArgument(spec.path, "must be ...") when `value` is outside the range.
Status CheckRange(const ParameterSpec& spec, double value);

}  // namespace swingplate::convert
