#include "service/rpc_errors.h"

#include <cstdio>
#include <utility>

#include "google/rpc/error_details.pb.h"
#include "google/rpc/status.pb.h"

namespace swingplate::service {
namespace {

grpc::Status WithDetails(grpc::StatusCode code, const std::string& message,
                         const google::protobuf::Message& detail) {
  google::rpc::Status status;
  status.set_code(static_cast<int>(code));
  status.set_message(message);
  status.add_details()->PackFrom(detail);
  return grpc::Status(code, message, status.SerializeAsString());
}

}  // namespace

std::string FormatNumber(double value) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", value);
  return buf;
}

std::string JoinFieldPath(std::string_view prefix, std::string_view field) {
  if (prefix.empty()) return std::string(field);
  if (field.empty()) return std::string(prefix);
  std::string out(prefix);
  if (field.front() != '[') out += '.';
  out += field;
  return out;
}

void Violations::Add(std::string field, std::string description) {
  list_.push_back({std::move(field), std::move(description)});
}

void Violations::Add(const Status& status, std::string_view prefix) {
  if (status.ok()) return;
  if (status.code() == StatusCode::kInvalidArgument && !status.problems().empty()) {
    for (const FieldProblem& p : status.problems()) Add(JoinFieldPath(prefix, p.field), p.rule);
  } else {
    Add(std::string(prefix), status.message());
  }
}

grpc::Status Violations::ToStatus() const {
  if (list_.empty()) return grpc::Status::OK;
  std::string message = list_.front().field + ": " + list_.front().description;
  if (list_.size() > 1) message += " (and " + std::to_string(list_.size() - 1) + " more)";
  google::rpc::BadRequest bad_request;
  for (const FieldViolation& v : list_) {
    if (static_cast<size_t>(bad_request.field_violations_size()) == kMaxReportedViolations) break;
    auto* fv = bad_request.add_field_violations();
    fv->set_field(v.field);
    fv->set_description(v.description);
  }
  return WithDetails(grpc::StatusCode::INVALID_ARGUMENT, message, bad_request);
}

grpc::Status InvalidArgument(std::string field, std::string description) {
  Violations v;
  v.Add(std::move(field), std::move(description));
  return v.ToStatus();
}

grpc::Status ResourceExhausted(std::string limit, std::string description) {
  google::rpc::QuotaFailure quota;
  auto* violation = quota.add_violations();
  violation->set_subject(limit);
  violation->set_description(description);
  return WithDetails(grpc::StatusCode::RESOURCE_EXHAUSTED, limit + ": " + description, quota);
}

grpc::Status ToGrpcStatus(const Status& status, std::string_view prefix) {
  if (status.ok()) return grpc::Status::OK;
  if (status.code() == StatusCode::kInvalidArgument) {
    Violations v;
    v.Add(status, prefix);
    return v.ToStatus();
  }
  return grpc::Status(static_cast<grpc::StatusCode>(status.code()), status.message());
}

}  // namespace swingplate::service
