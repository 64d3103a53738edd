// The gateway's JSON: requests and results in the proto3 JSON mapping
// (google/protobuf/util/json_util.h; field names as in the .proto, every
// scalar printed, 64-bit integers as strings), and errors as
//   {"error": {"code": "INVALID_ARGUMENT", "message": "...",
//              "field_violations": [{"field": "...", "description": "..."}],
//              "quota_violations": [{"subject": "...", "description": "..."}]}}
// with the HTTP status that fits the gRPC code. The server's
// google.rpc.BadRequest / QuotaFailure details become the two lists, so the
// page can show each message next to the field it names.
//
// Thread safety: pure functions.
#pragma once

#include <google/protobuf/message.h>
#include <grpcpp/support/status.h>

#include <string>
#include <string_view>

namespace swingplate::dashboard {

std::string ToJson(const google::protobuf::Message& message);

// Parses `body` into `message` (unknown fields rejected). On failure returns
// false and sets `error_json` to an error body naming the field the parser
// complained about ("body" when it named none), the text quoted by Excerpt.
bool ParseJson(std::string_view body, google::protobuf::Message* message, std::string* error_json);

// The error body for a failed call (details decoded as above).
std::string ErrorJson(const grpc::Status& status);
// A gateway-side rejection of one field (HTTP 400).
std::string FieldErrorJson(std::string_view field, std::string_view description);

int HttpStatusFor(grpc::StatusCode code);

// A JSON string literal (quotes included) for arbitrary bytes: control
// characters escaped, invalid UTF-8 replaced, so any text is safe to embed.
std::string JsonString(std::string_view text);

}  // namespace swingplate::dashboard
