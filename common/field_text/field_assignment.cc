#include "field_text/field_assignment.h"

#include <google/protobuf/util/json_util.h>

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <regex>

#include "text/excerpt.h"

namespace swingplate::field_text {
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
  // Numbers JSON spells differently (".5", "5.", "+1", "1E3") keep their value:
  // the shortest text that reads back as the same double.
  char* end = nullptr;
  const double number = std::strtod(text.c_str(), &end);
  if (!text.empty() && end == text.c_str() + text.size() && std::isfinite(number)) {
    char buffer[32];
    const auto result = std::to_chars(buffer, buffer + sizeof buffer, number);
    return std::string(buffer, result.ptr);
  }
  return JsonQuoted(text);  // enum names, the preset, the label; "NaN"/"Infinity" for doubles
}

}  // namespace

std::optional<std::string> JsonFragment(std::string_view path, std::string_view value) {
  static const std::regex segment(R"([A-Za-z_][A-Za-z0-9_]*)");
  std::string open, close;
  size_t start = 0;
  while (true) {
    const size_t dot = path.find('.', start);
    const std::string name(
        path.substr(start, dot == std::string_view::npos ? path.npos : dot - start));
    if (!std::regex_match(name, segment)) return std::nullopt;
    open += '{';
    open += JsonQuoted(name);
    open += ':';
    close += '}';
    if (dot == std::string_view::npos) break;
    start = dot + 1;
  }
  return open + JsonValue(value) + close;
}

Status MergeFieldValue(std::string_view path, std::string_view value,
                       google::protobuf::Message* message, const std::string& flag) {
  const std::string assignment = std::string(path) + "=" + std::string(value);
  const std::optional<std::string> fragment = JsonFragment(path, value);
  if (!fragment) {
    return Status::InvalidArgument(
        flag, Excerpt(path) + " is not a field path (dot-separated field names)");
  }
  std::unique_ptr<google::protobuf::Message> part(message->New());
  const auto status = google::protobuf::util::JsonStringToMessage(*fragment, part.get());
  if (!status.ok()) {
    return Status::InvalidArgument(flag,
                                   Excerpt(assignment) + ": " + std::string(status.message()));
  }
  message->MergeFrom(*part);
  return Status::Ok();
}

}  // namespace swingplate::field_text
