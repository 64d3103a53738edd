// ScenarioFromJson and ToJson: the proto3 JSON mapping (protobuf's json_util),
// so that one file format serves the CLI, the server and the clients.
#include <google/protobuf/util/json_util.h>

#include "convert/scenario_conversion.h"

namespace swingplate::convert {
namespace {

bool IsPathText(std::string_view s) {
  if (s.empty()) return false;
  for (char c : s) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '_' || c == '.' || c == '[' || c == ']';
    if (!ok) return false;
  }
  return true;
}

// json_util (protobuf 3.21) reports "(parent.path) name: Cannot find field."
// for unknown fields and "(path.to.field): invalid value ..." for bad values;
// turn both into an InvalidArgument naming the full field path.
Status JsonError(std::string_view text) {
  std::string_view context, rest = text;
  if (!rest.empty() && rest.front() == '(') {
    const size_t close = rest.find(')');
    if (close != std::string_view::npos) {
      context = rest.substr(1, close - 1);
      rest = rest.substr(close + 1);
      if (!rest.empty() && rest.front() == ' ') rest.remove_prefix(1);
    }
  }
  std::string field(context);
  if (rest.rfind(": ", 0) != 0) {  // a field name follows the context
    const size_t colon = rest.find(": ");
    const std::string_view name = rest.substr(0, colon);
    if (colon != std::string_view::npos && IsPathText(name)) {
      field = field.empty() ? std::string(name) : field + "." + std::string(name);
      rest = rest.substr(colon);
    }
  }
  if (field.empty() || rest.rfind(": ", 0) != 0)
    return Status::InvalidArgument("json", std::string(text));
  rest.remove_prefix(2);
  if (rest == "Cannot find field.") return Status::InvalidArgument(field, "unknown field");
  return Status::InvalidArgument(field, std::string(rest));
}

}  // namespace

Result<v1::Scenario> ScenarioFromJson(std::string_view json) {
  v1::Scenario message;
  google::protobuf::util::JsonParseOptions options;
  options.ignore_unknown_fields = false;
  const auto status = google::protobuf::util::JsonStringToMessage(
      google::protobuf::StringPiece(json.data(), json.size()), &message, options);
  if (!status.ok()) {
    const auto text = status.message();
    return JsonError(std::string_view(text.data(), text.size()));
  }
  return message;
}

std::string ToJson(const google::protobuf::Message& message, bool pretty) {
  google::protobuf::util::JsonPrintOptions options;
  options.add_whitespace = pretty;
  options.preserve_proto_field_names = true;
  options.always_print_primitive_fields = true;
  std::string out;
  // Printing a valid in-memory message cannot fail (the only errors are for
  // Any/well-known types without a resolver, which these messages do not use).
  (void)google::protobuf::util::MessageToJsonString(message, &out, options);
  if (!out.empty() && out.back() == '\n') out.pop_back();  // the pretty printer ends with one
  return out;
}

}  // namespace swingplate::convert
