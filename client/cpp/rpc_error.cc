#include "rpc_error.h"

#include <sstream>

#include "google/rpc/error_details.pb.h"
#include "google/rpc/status.pb.h"

namespace swingplate::cli {

RpcErrorDetails DecodeErrorDetails(const grpc::Status& status) {
  RpcErrorDetails details;
  google::rpc::Status rich;
  if (status.error_details().empty() || !rich.ParseFromString(status.error_details()))
    return details;
  for (const auto& any : rich.details()) {
    google::rpc::BadRequest bad_request;
    google::rpc::QuotaFailure quota;
    if (any.UnpackTo(&bad_request)) {
      for (const auto& v : bad_request.field_violations()) {
        details.field_violations.emplace_back(v.field(), v.description());
      }
    } else if (any.UnpackTo(&quota)) {
      for (const auto& v : quota.violations()) {
        details.quota_violations.emplace_back(v.subject(), v.description());
      }
    }
  }
  return details;
}

ExitCode ExitCodeFor(grpc::StatusCode code) {
  switch (code) {
    case grpc::StatusCode::OK:
      return ExitCode::kOk;
    case grpc::StatusCode::UNAVAILABLE:
      return ExitCode::kUnreachable;
    case grpc::StatusCode::DEADLINE_EXCEEDED:
      return ExitCode::kDeadline;
    case grpc::StatusCode::RESOURCE_EXHAUSTED:
      return ExitCode::kLimit;
    case grpc::StatusCode::INVALID_ARGUMENT:
    case grpc::StatusCode::NOT_FOUND:
    case grpc::StatusCode::ALREADY_EXISTS:
    case grpc::StatusCode::FAILED_PRECONDITION:
    case grpc::StatusCode::OUT_OF_RANGE:
    case grpc::StatusCode::PERMISSION_DENIED:
    case grpc::StatusCode::UNAUTHENTICATED:
    case grpc::StatusCode::UNIMPLEMENTED:
      return ExitCode::kRejected;
    default:
      return ExitCode::kServerError;
  }
}

CliError RpcError(const grpc::Status& status, std::string_view what, std::string_view target) {
  std::ostringstream text;
  switch (status.error_code()) {
    case grpc::StatusCode::UNAVAILABLE:
      text << "cannot reach the server at '" << target << "' (" << what
           << "): " << status.error_message()
           << "\n  is the server running? check --target (and --tls)";
      break;
    case grpc::StatusCode::DEADLINE_EXCEEDED:
      text << what << ": no answer from '" << target << "' within the deadline (raise --timeout)";
      break;
    case grpc::StatusCode::INVALID_ARGUMENT:
      text << what << ": the server rejected the request: " << status.error_message();
      break;
    case grpc::StatusCode::RESOURCE_EXHAUSTED:
      text << what << ": over a server limit: " << status.error_message();
      break;
    case grpc::StatusCode::UNAUTHENTICATED:
      text << what << ": the server did not accept the credentials: " << status.error_message()
           << "\n  give a bearer token: --token-file, $SWINGPLATE_TOKEN or --token";
      break;
    default:
      text << what << " failed (" << static_cast<int>(status.error_code())
           << "): " << status.error_message();
  }
  const RpcErrorDetails details = DecodeErrorDetails(status);
  for (const auto& [field, description] : details.field_violations) {
    text << "\n  " << field << ": " << description;
  }
  for (const auto& [subject, description] : details.quota_violations) {
    text << "\n  limit " << subject << ": " << description;
  }
  return {ExitCodeFor(status.error_code()), text.str()};
}

}  // namespace swingplate::cli
