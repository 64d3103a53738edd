#include "scenario_input.h"

#include <google/protobuf/util/json_util.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <regex>
#include <sstream>

#include "number_format.h"

namespace swingplate::cli {
namespace {

std::string JsonQuoted(std::string_view text) {
  std::string out = "\"";
  for (char c : text) {
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\t':
        out += "\\t";
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char buffer[8];
          std::snprintf(buffer, sizeof buffer, "\\u%04x", c);
          out += buffer;
        } else {
          out += c;
        }
    }
  }
  return out + "\"";
}

std::string JsonValue(std::string_view value) {
  static const std::regex json_number(R"(-?(0|[1-9][0-9]*)(\.[0-9]+)?([eE][+-]?[0-9]+)?)");
  const std::string text(value);
  if (std::regex_match(text, json_number)) return text;
  if (text == "true" || text == "false" || text == "null") return text;
  // Numbers JSON spells differently (".5", "5.", "+1", "1E3") keep their value.
  char* end = nullptr;
  const double number = std::strtod(text.c_str(), &end);
  if (!text.empty() && end == text.c_str() + text.size() && std::isfinite(number)) {
    return FormatDouble(number);
  }
  return JsonQuoted(text);  // enum names, the preset, the label; "NaN"/"Infinity" for doubles
}

}  // namespace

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
  if (!file.empty() || preset || label || !sets.empty()) return true;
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

CliResult<std::string> JsonFragment(std::string_view path, std::string_view value) {
  static const std::regex segment(R"([A-Za-z_][A-Za-z0-9_]*)");
  std::string open, close;
  size_t start = 0;
  while (true) {
    const size_t dot = path.find('.', start);
    const std::string name(
        path.substr(start, dot == std::string_view::npos ? path.npos : dot - start));
    if (!std::regex_match(name, segment)) {
      return UsageError(Quote(path) + " is not a field path (dot-separated field names)");
    }
    open += '{';
    open += JsonQuoted(name);
    open += ':';
    close += '}';
    if (dot == std::string_view::npos) break;
    start = dot + 1;
  }
  return open + JsonValue(value) + close;
}

CliStatus ApplySet(std::string_view assignment, google::protobuf::Message* message) {
  const size_t equals = assignment.find('=');
  if (equals == std::string_view::npos || equals == 0) {
    return UsageError("--set expects path=value, got '" + std::string(assignment) + "'");
  }
  const std::string path = ExpandAlias(assignment.substr(0, equals));
  auto fragment = JsonFragment(path, assignment.substr(equals + 1));
  if (!fragment.ok()) return fragment.error();
  std::unique_ptr<google::protobuf::Message> part(message->New());
  const auto status = google::protobuf::util::JsonStringToMessage(*fragment, part.get());
  if (!status.ok()) {
    return UsageError("--set " + std::string(assignment) + ": " + std::string(status.message()));
  }
  message->MergeFrom(*part);
  return Success();
}

CliResult<v1::Scenario> BuildScenario(const ScenarioFlags& flags) {
  v1::Scenario scenario;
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
  for (const auto& assignment : flags.sets) {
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
