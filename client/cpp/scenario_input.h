// Scenario input: builds a swingplate.v1.Scenario from what the user typed: a
// JSON file (the proto3 JSON mapping, the same format as the local tools),
// then the short flags (--stiffness, --dl, ...), then `--set path=value` in
// order. A `--set` becomes a JSON fragment ({"model":{"delta_l_m":1e-4}})
// parsed with protobuf's json_util and merged, so every field (numbers,
// booleans, enum names, the preset) is settable without knowing the server.
//
// Thread safety: pure functions.
#pragma once

#include <google/protobuf/message.h>

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "cli_result.h"
#include "swingplate/v1/scenario.pb.h"

namespace swingplate::cli {

// The short names of the proto's documented aliases (Axis.field), with the
// field path each stands for. --set and --axis accept them too.
struct ScenarioAlias {
  const char* alias;
  const char* path;
  const char* help;
};
const std::vector<ScenarioAlias>& ScenarioAliases();
// Alias -> path; anything else is returned unchanged.
std::string ExpandAlias(std::string_view path_or_alias);

struct ScenarioFlags {
  std::string file;  // JSON scenario; empty = none
  std::optional<std::string> preset;
  std::vector<std::optional<double>> alias_values;  // parallel to ScenarioAliases()
  std::vector<std::string> sets;                    // "path=value"
  std::optional<std::string> label;
  std::vector<std::string> stop_sets;  // --semicycles / --final-time as path=value
  std::string max_time_set;            // --max-time as path=value; empty = none

  ScenarioFlags() : alias_values(ScenarioAliases().size()) {}
  bool any() const;
};

CliResult<std::string> ReadTextFile(const std::string& path);

// JSON -> message (unknown fields rejected); `source` names the input in errors.
CliStatus ParseJsonInto(std::string_view json, google::protobuf::Message* message,
                        std::string_view source);

// The JSON file at `path` -> message.
CliStatus ParseJsonFile(const std::string& path, google::protobuf::Message* message);

// Applies "path=value" to `message` (field_text::MergeFieldValue: numbers,
// booleans, enum names, strings).
CliStatus ApplySet(std::string_view assignment, google::protobuf::Message* message);

CliResult<v1::Scenario> BuildScenario(const ScenarioFlags& flags);

// Message -> JSON (proto field names, every field printed; `pretty` indents).
std::string ToJson(const google::protobuf::Message& message, bool pretty);

}  // namespace swingplate::cli
