#include "scenario_input.h"

#include <google/protobuf/util/json_util.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "field_text/field_assignment.h"
#include "number_format.h"

namespace swingplate::cli {

const std::vector<ScenarioAlias>& ScenarioAliases() {
  static const std::vector<ScenarioAlias> aliases = {
      {"stiffness", "model.stiffness_n_per_m", "member stiffness c [N/m] (all three)"},
      {"damping", "model.damping_factor", "damping factor D (beta = 2 D sqrt(3 c m4) / 3)"},
      {"viscosity", "model.viscosity_n_s_per_m", "dashpot viscosity beta [N s/m]"},
      {"dl", "model.delta_l_m", "design variant Dl: link 2 longer by Dl [m]"},
      {"db", "model.delta_b_m", "design variant Db: b1 -= Db, b2 += Db [m]"},
      {"r", "model.friction_radius_m", "friction radius r of all hinges [m]"},
      {"m0", "model.friction_torque_nm", "friction torque M0 of all hinges [N m]"},
      {"phi1", "initial.equilibrium.phi1_deg", "initial angle phi1(0) [deg]"},
  };
  return aliases;
}

std::string ExpandAlias(std::string_view path_or_alias) {
  for (const auto& a : ScenarioAliases()) {
    if (path_or_alias == a.alias) return a.path;
  }
  return std::string(path_or_alias);
}

bool ScenarioFlags::any() const {
  if (!file.empty() || preset || label || !sets.empty() || !stop_sets.empty() ||
      !max_time_set.empty()) {
    return true;
  }
  for (const auto& v : alias_values) {
    if (v) return true;
  }
  return false;
}

CliResult<std::string> ReadTextFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return InputError("cannot read '" + path + "'");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

CliStatus ParseJsonInto(std::string_view json, google::protobuf::Message* message,
                        std::string_view source) {
  const auto status = google::protobuf::util::JsonStringToMessage(
      google::protobuf::StringPiece(json.data(), json.size()), message);
  if (!status.ok()) {
    return InputError(std::string(source) + " is not a valid " + message->GetTypeName() +
                      " (proto JSON): " + std::string(status.message()));
  }
  return Success();
}

CliStatus ParseJsonFile(const std::string& path, google::protobuf::Message* message) {
  auto text = ReadTextFile(path);
  if (!text.ok()) return text.error();
  return ParseJsonInto(*text, message, Quote(path));
}

CliStatus ApplySet(std::string_view assignment, google::protobuf::Message* message) {
  const size_t equals = assignment.find('=');
  if (equals == std::string_view::npos || equals == 0) {
    return UsageError("--set expects path=value, got '" + std::string(assignment) + "'");
  }
  const std::string path = ExpandAlias(assignment.substr(0, equals));
  const Status merged =
      field_text::MergeFieldValue(path, assignment.substr(equals + 1), message, "--set");
  if (!merged.ok()) return UsageError(merged.message());
  return Success();
}

CliResult<v1::Scenario> BuildScenario(const ScenarioFlags& flags) {
  v1::Scenario scenario;
  if (!flags.file.empty() && !std::filesystem::is_regular_file(flags.file)) {
    return UsageError("File does not exist: " + flags.file);
  }
  if (!flags.file.empty()) {
    if (auto parsed = ParseJsonFile(flags.file, &scenario); !parsed.ok()) return parsed.error();
  }
  if (flags.preset) scenario.set_preset(*flags.preset);
  if (flags.label) scenario.set_label(*flags.label);
  const auto& aliases = ScenarioAliases();
  for (size_t i = 0; i < aliases.size(); ++i) {
    if (!flags.alias_values[i]) continue;
    const std::string assignment =
        std::string(aliases[i].path) + "=" + FormatDouble(*flags.alias_values[i]);
    if (auto set = ApplySet(assignment, &scenario); !set.ok()) {
      return set.error();
    }
  }
  std::vector<std::string> sets = flags.stop_sets;  // the stop flags, then --set
  if (!flags.max_time_set.empty()) sets.push_back(flags.max_time_set);
  sets.insert(sets.end(), flags.sets.begin(), flags.sets.end());
  for (const auto& assignment : sets) {
    if (auto set = ApplySet(assignment, &scenario); !set.ok()) return set.error();
  }
  return scenario;
}

std::string ToJson(const google::protobuf::Message& message, bool pretty) {
  google::protobuf::util::JsonPrintOptions options;
  options.add_whitespace = pretty;
  options.preserve_proto_field_names = true;
  options.always_print_primitive_fields = true;
  std::string json;
  (void)google::protobuf::util::MessageToJsonString(message, &json, options);
  if (pretty && !json.empty() && json.back() == '\n') json.pop_back();
  return json;
}

}  // namespace swingplate::cli
