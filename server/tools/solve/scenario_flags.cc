#include "tools/solve/scenario_flags.h"

#include <charconv>
#include <fstream>
#include <string_view>

#include "convert/field_paths.h"
#include "convert/scenario_conversion.h"
#include "field_text/field_assignment.h"
#include "text/excerpt.h"

namespace swingplate::solve {
namespace {

std::optional<double> ParseNumber(std::string_view text) {
  double value = 0.0;
  const char* end = text.data() + text.size();
  auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (ec != std::errc() || ptr != end || text.empty()) return std::nullopt;
  return value;
}

// A scenario is a few kilobytes; the bound keeps /dev/zero or a wrong file
// from being read forever (the server's own limit is its message size).
constexpr size_t kMaxScenarioFileBytes = 4u << 20;

Result<v1::Scenario> ReadScenarioFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Status::InvalidArgument("--scenario", "cannot open " + Excerpt(path));
  std::string text;
  char chunk[1 << 16];
  while (in && text.size() <= kMaxScenarioFileBytes) {
    in.read(chunk, sizeof chunk);
    text.append(chunk, static_cast<size_t>(in.gcount()));
  }
  if (in.bad()) return Status::InvalidArgument("--scenario", "cannot read " + Excerpt(path));
  if (text.size() > kMaxScenarioFileBytes) {
    return Status::InvalidArgument("--scenario", Excerpt(path) + " is larger than " +
                                                     std::to_string(kMaxScenarioFileBytes >> 20) +
                                                     " MiB (not a scenario JSON file)");
  }
  return convert::ScenarioFromJson(text);
}

// first_semicycle | semicycles:N | time:T
Status ApplyStop(const std::string& spec, v1::Scenario* message) {
  const std::string_view s(spec);
  const size_t colon = s.find(':');
  const std::string_view kind = s.substr(0, colon);
  const std::optional<double> value =
      colon == std::string_view::npos ? std::nullopt : ParseNumber(s.substr(colon + 1));
  v1::StopCondition& stop = *message->mutable_stop();
  if (kind == "first_semicycle" && colon == std::string_view::npos) {
    stop.set_kind(v1::STOP_FIRST_SEMICYCLE);
    return Status::Ok();
  }
  if (kind == "semicycles" && value) {
    stop.set_kind(v1::STOP_SEMICYCLES);
    return convert::SetScenarioNumber(message, "stop.semicycles", *value, "--stop");
  }
  if (kind == "time" && value) {
    stop.set_kind(v1::STOP_FINAL_TIME);
    return convert::SetScenarioNumber(message, "stop.final_time_s", *value, "--stop");
  }
  return Status::InvalidArgument(
      "--stop", "expected first_semicycle, semicycles:N or time:T, got \"" + spec + "\"");
}

// path=value: a number through SetScenarioNumber (the field's own checks:
// whole numbers for integer fields), anything else (an enum name, true or
// false, a string) through the same JSON-fragment merge as the `swingplate`
// client's --set; paths and aliases as the server knows them.
Status ApplySet(const std::string& assignment, v1::Scenario* message) {
  const size_t eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0) {
    return Status::InvalidArgument("--set", "expected path=value, got " + Excerpt(assignment));
  }
  const std::string_view text = std::string_view(assignment).substr(eq + 1);
  const std::string given = assignment.substr(0, eq);
  if (const std::optional<double> value = ParseNumber(text)) {
    return convert::SetScenarioNumber(message, given, *value, given);
  }
  std::string path = given;  // aliases name numeric fields; this is for the others
  for (const auto& [alias, canonical] : convert::ScenarioAliases()) {
    if (alias == given) path = canonical;
  }
  return field_text::MergeFieldValue(path, text, message, "--set");
}

}  // namespace

Result<v1::Scenario> BuildScenarioMessage(const ScenarioFlags& flags) {
  v1::Scenario message;
  if (!flags.scenario_file.empty()) {
    Result<v1::Scenario> file = ReadScenarioFile(flags.scenario_file);
    if (!file.ok()) return file.status();
    message = std::move(file).value();
  }
  if (flags.preset) message.set_preset(*flags.preset);
  if (flags.label) message.set_label(*flags.label);

  // An explicit initial state keeps its kind: --phi1-deg then sets its phi1.
  const char* phi1_path = message.initial().has_explicit_state() ? "initial.explicit_state.phi1_deg"
                                                                 : "initial.equilibrium.phi1_deg";
  const std::pair<const std::optional<double>*, const char*> named[] = {
      {&flags.stiffness, "stiffness"},
      {&flags.damping, "damping"},
      {&flags.viscosity, "viscosity"},
      {&flags.dl, "dl"},
      {&flags.db, "db"},
      {&flags.r, "r"},
      {&flags.m0, "m0"},
      {&flags.phi1_deg, phi1_path},
      {&flags.step, "step"},
  };
  for (const auto& [value, path] : named) {
    if (!value->has_value()) continue;
    if (Status s = convert::SetScenarioNumber(&message, path, **value, path); !s.ok()) return s;
  }

  if (flags.method) {
    if (*flags.method == "fixed_point") {
      message.mutable_solver()->set_friction_method(v1::FRICTION_METHOD_FIXED_POINT);
    } else if (*flags.method == "newton") {
      message.mutable_solver()->set_friction_method(v1::FRICTION_METHOD_NEWTON);
    } else {
      return Status::InvalidArgument("--method", "expected fixed_point or newton");
    }
  }
  if (flags.integrator) {
    if (*flags.integrator == "rk4") {
      message.mutable_solver()->set_integrator(v1::INTEGRATOR_RK4);
    } else if (*flags.integrator == "dp45") {
      message.mutable_solver()->set_integrator(v1::INTEGRATOR_DORMAND_PRINCE_45);
    } else {
      return Status::InvalidArgument("--integrator", "expected rk4 or dp45");
    }
  }
  if (flags.stop) {
    if (Status s = ApplyStop(*flags.stop, &message); !s.ok()) return s;
  }

  for (const std::string& assignment : flags.sets) {
    if (Status s = ApplySet(assignment, &message); !s.ok()) return s;
  }
  return message;
}

}  // namespace swingplate::solve
