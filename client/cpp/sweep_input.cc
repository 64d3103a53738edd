#include "sweep_input.h"

#include <cmath>
#include <cstdlib>

namespace swingplate::cli {
namespace {

std::vector<std::string_view> Split(std::string_view text, char separator) {
  std::vector<std::string_view> parts;
  size_t start = 0;
  while (true) {
    const size_t at = text.find(separator, start);
    parts.push_back(text.substr(start, at == std::string_view::npos ? text.npos : at - start));
    if (at == std::string_view::npos) return parts;
    start = at + 1;
  }
}

bool ParseNumber(std::string_view text, double* value) {
  const std::string s(text);
  char* end = nullptr;
  *value = std::strtod(s.c_str(), &end);
  return !s.empty() && end == s.c_str() + s.size() && std::isfinite(*value);
}

}  // namespace

CliResult<v1::Axis> ParseAxis(std::string_view text, bool log_spacing) {
  const std::string flag = log_spacing ? "--log-axis" : "--axis";
  const size_t equals = text.find('=');
  if (equals == std::string_view::npos || equals == 0 || equals + 1 == text.size()) {
    return UsageError(flag + " expects field=start:stop:count or field=v1,v2,..., got '" +
                      std::string(text) + "'");
  }
  v1::Axis axis;
  axis.set_field(ExpandAlias(text.substr(0, equals)));
  std::string_view values = text.substr(equals + 1);
  if (values.substr(0, 4) == "log:") {
    log_spacing = true;
    values.remove_prefix(4);
  }
  const auto bad = [&](const std::string& why) {
    return UsageError(flag + " " + std::string(text) + ": " + why);
  };
  if (values.find(':') != std::string_view::npos) {
    const auto parts = Split(values, ':');
    double start = 0, stop = 0, count = 0;
    if (parts.size() != 3 || !ParseNumber(parts[0], &start) || !ParseNumber(parts[1], &stop) ||
        !ParseNumber(parts[2], &count)) {
      return bad("a spacing is start:stop:count with three numbers");
    }
    if (count < 1 || count != std::floor(count) || count > 4294967295.0) {
      return bad("count must be a whole number >= 1");
    }
    if (log_spacing && (start <= 0 || stop <= 0)) return bad("log spacing needs start, stop > 0");
    v1::Spacing* spacing = log_spacing ? axis.mutable_log() : axis.mutable_linear();
    spacing->set_start(start);
    spacing->set_stop(stop);
    spacing->set_count(static_cast<uint32_t>(count));
    return axis;
  }
  if (log_spacing) return bad("log spacing is start:stop:count");
  for (const auto part : Split(values, ',')) {
    double value = 0;
    if (!ParseNumber(part, &value)) return bad(Quote(part) + " is not a number");
    axis.mutable_list()->add_values(value);
  }
  return axis;
}

CliResult<v1::SweepSpec> BuildSweepSpec(const SweepFlags& flags) {
  v1::SweepSpec spec;
  if (!flags.sweep_file.empty()) {
    if (auto parsed = ParseJsonFile(flags.sweep_file, &spec); !parsed.ok()) return parsed.error();
  }
  if (flags.base.any()) {
    auto base = BuildScenario(flags.base);
    if (!base.ok()) return base.error();
    spec.mutable_base()->MergeFrom(*base);
  }
  for (const auto& text : flags.axes) {
    auto axis = ParseAxis(text, false);
    if (!axis.ok()) return axis.error();
    *spec.add_axes() = *axis;
  }
  for (const auto& text : flags.log_axes) {
    auto axis = ParseAxis(text, true);
    if (!axis.ok()) return axis.error();
    *spec.add_axes() = *axis;
  }
  if (flags.zip) spec.set_combination(v1::COMBINATION_ZIP);
  if (spec.axes_size() == 0 && spec.scenarios_size() == 0) {
    return UsageError("a sweep needs at least one --axis (or --sweep FILE with axes or scenarios)");
  }
  if (spec.axes_size() > 0 && spec.scenarios_size() > 0) {
    return UsageError("a sweep has either axes or an explicit list of scenarios, not both");
  }
  return spec;
}

}  // namespace swingplate::cli
