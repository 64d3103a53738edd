// RPC errors for people: maps a failed grpc::Status to a CliError with a
// distinct exit code and a message that says what to do, including the
// server's google.rpc.BadRequest field violations and QuotaFailure limits
// decoded from the status details.
//
// Thread safety: pure functions.
#pragma once

#include <grpcpp/grpcpp.h>

#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "cli_result.h"

namespace swingplate::cli {

// (field, description) of each google.rpc.BadRequest.FieldViolation and
// (subject, description) of each google.rpc.QuotaFailure.Violation.
struct RpcErrorDetails {
  std::vector<std::pair<std::string, std::string>> field_violations;
  std::vector<std::pair<std::string, std::string>> quota_violations;
};
RpcErrorDetails DecodeErrorDetails(const grpc::Status& status);

ExitCode ExitCodeFor(grpc::StatusCode code);

// `what` names the call ("Simulate"), `target` the server address.
CliError RpcError(const grpc::Status& status, std::string_view what, std::string_view target);

}  // namespace swingplate::cli
