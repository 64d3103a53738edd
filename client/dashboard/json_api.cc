#include "json_api.h"

#include <google/protobuf/util/json_util.h>

#include <cstdio>

#include "rpc_error.h"
#include "text/excerpt.h"

namespace swingplate::dashboard {
namespace {

std::string_view CodeName(grpc::StatusCode code) {
  static constexpr std::string_view kNames[] = {"OK",
                                                "CANCELLED",
                                                "UNKNOWN",
                                                "INVALID_ARGUMENT",
                                                "DEADLINE_EXCEEDED",
                                                "NOT_FOUND",
                                                "ALREADY_EXISTS",
                                                "PERMISSION_DENIED",
                                                "RESOURCE_EXHAUSTED",
                                                "FAILED_PRECONDITION",
                                                "ABORTED",
                                                "OUT_OF_RANGE",
                                                "UNIMPLEMENTED",
                                                "INTERNAL",
                                                "UNAVAILABLE",
                                                "DATA_LOSS",
                                                "UNAUTHENTICATED"};
  const auto i = static_cast<size_t>(code);
  return i < std::size(kNames) ? kNames[i] : "UNKNOWN";
}

// Length of a valid UTF-8 sequence at `s` (0 if invalid).
size_t Utf8Length(std::string_view s) {
  const auto b0 = static_cast<unsigned char>(s[0]);
  size_t n = b0 < 0x80           ? 1
             : (b0 >> 5) == 0x6  ? 2
             : (b0 >> 4) == 0xE  ? 3
             : (b0 >> 3) == 0x1E ? 4
                                 : 0;
  if (n == 0 || n > s.size()) return 0;
  for (size_t i = 1; i < n; ++i) {
    if ((static_cast<unsigned char>(s[i]) >> 6) != 0x2) return 0;
  }
  return n;
}

}  // namespace

std::string JsonString(std::string_view text) {
  std::string out = "\"";
  for (size_t i = 0; i < text.size();) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += static_cast<char>(c);
      ++i;
    } else if (c < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", c);
      out += buf;
      ++i;
    } else {
      const size_t n = Utf8Length(text.substr(i));
      if (n == 0) {
        out += "\\ufffd";
        ++i;
      } else {
        out.append(text.substr(i, n));
        i += n;
      }
    }
  }
  out += '"';
  return out;
}

std::string ToJson(const google::protobuf::Message& message) {
  google::protobuf::util::JsonPrintOptions options;
  options.preserve_proto_field_names = true;
  options.always_print_primitive_fields = true;
  std::string out;
  if (!google::protobuf::util::MessageToJsonString(message, &out, options).ok()) return "{}";
  return out;
}

bool ParseJson(std::string_view body, google::protobuf::Message* message, std::string* error_json) {
  google::protobuf::util::JsonParseOptions options;
  options.ignore_unknown_fields = false;
  const auto status = google::protobuf::util::JsonStringToMessage(
      google::protobuf::StringPiece(body.data(), body.size()), message, options);
  if (status.ok()) return true;
  // The parser names the field as "(parent) name: why" or "name: why".
  const std::string text(status.message());
  std::string field = "body";
  std::string why = text;
  const size_t colon = text.find(": ");
  if (colon != std::string::npos && colon > 0 && colon < 200) {
    std::string name = text.substr(0, colon);
    if (name.front() == '(') {
      const size_t close = name.find(") ");
      if (close != std::string::npos)
        name = name.substr(1, close - 1) + "." + name.substr(close + 2);
    }
    if (name.find_first_of(" \"{}") == std::string::npos) {
      field = name;
      why = text.substr(colon + 2);
    }
  }
  *error_json = FieldErrorJson(field, "not a valid " + message->GetDescriptor()->full_name() +
                                          " in the proto JSON mapping: " + Excerpt(why, 200));
  return false;
}

std::string FieldErrorJson(std::string_view field, std::string_view description) {
  std::string out = R"({"error":{"code":"INVALID_ARGUMENT","message":)";
  out += JsonString(std::string(field) + ": " + std::string(description));
  out += R"(,"field_violations":[{"field":)";
  out += JsonString(field);
  out += R"(,"description":)";
  out += JsonString(description);
  out += R"(}],"quota_violations":[]}})";
  return out;
}

std::string ErrorJson(const grpc::Status& status) {
  const cli::RpcErrorDetails details = cli::DecodeErrorDetails(status);
  std::string out = R"({"error":{"code":")";
  out += CodeName(status.error_code());
  out += R"(","message":)";
  out += JsonString(status.error_message());
  out += R"(,"field_violations":[)";
  for (size_t i = 0; i < details.field_violations.size(); ++i) {
    out += i ? "," : "";
    out += R"({"field":)" + JsonString(details.field_violations[i].first) + R"(,"description":)" +
           JsonString(details.field_violations[i].second) + "}";
  }
  out += R"(],"quota_violations":[)";
  for (size_t i = 0; i < details.quota_violations.size(); ++i) {
    out += i ? "," : "";
    out += R"({"subject":)" + JsonString(details.quota_violations[i].first) + R"(,"description":)" +
           JsonString(details.quota_violations[i].second) + "}";
  }
  out += "]}}";
  return out;
}

int HttpStatusFor(grpc::StatusCode code) {
  switch (code) {
    case grpc::StatusCode::OK:
      return 200;
    case grpc::StatusCode::INVALID_ARGUMENT:
    case grpc::StatusCode::OUT_OF_RANGE:
      return 400;
    case grpc::StatusCode::UNAUTHENTICATED:
      return 401;
    case grpc::StatusCode::PERMISSION_DENIED:
      return 403;
    case grpc::StatusCode::NOT_FOUND:
      return 404;
    case grpc::StatusCode::ALREADY_EXISTS:
    case grpc::StatusCode::FAILED_PRECONDITION:
    case grpc::StatusCode::ABORTED:
      return 409;
    case grpc::StatusCode::RESOURCE_EXHAUSTED:
      return 429;
    case grpc::StatusCode::CANCELLED:
      return 499;
    case grpc::StatusCode::UNIMPLEMENTED:
      return 501;
    case grpc::StatusCode::UNAVAILABLE:
      return 503;
    case grpc::StatusCode::DEADLINE_EXCEEDED:
      return 504;
    default:
      return 502;
  }
}

}  // namespace swingplate::dashboard
