// RPC errors: builds the grpc::Status values the service answers with, in the
// shape service.proto promises. INVALID_ARGUMENT carries a google.rpc.BadRequest
// (one FieldViolation per problem, field paths prefixed by the request field,
// e.g. "scenario.model.stiffness_n_per_m"); RESOURCE_EXHAUSTED carries a
// google.rpc.QuotaFailure whose subject is the limit's name
// ("max_samples_per_call"). Both travel as a serialized google.rpc.Status in
// grpc::Status::error_details() (the grpc-status-details-bin trailer).
//
// Thread safety: stateless functions and a plain value type.
#pragma once

#include <grpcpp/support/status.h>

#include <string>
#include <string_view>
#include <vector>

#include "status/status.h"

namespace swingplate::service {

inline constexpr size_t kMaxReportedViolations = 16;

struct FieldViolation {
  std::string field;        // full request path, e.g. "sweep.axes[0].field"
  std::string description;  // the rule, e.g. "must be > 0"
};

// Collects violations while a request is checked; empty() means valid.
class Violations {
 public:
  void Add(std::string field, std::string description);
  // Adds an InvalidArgument solver/convert Status, prefixing its field path
  // with `prefix` ("scenario" -> "scenario.model.stiffness_n_per_m"), one
  // violation per problem of a multi-problem status (status/problem_list.h).
  // A status without a field (or of another code) is recorded under `prefix`.
  void Add(const Status& status, std::string_view prefix);
  bool empty() const { return list_.empty(); }
  size_t size() const { return list_.size(); }
  const std::vector<FieldViolation>& list() const { return list_; }
  // INVALID_ARGUMENT; the message is "field: rule" of the first violation,
  // followed by "(and N more)" when there are several. The BadRequest detail
  // lists the first kMaxReportedViolations: details travel in a trailer, and
  // one over the client's metadata limit would hide the real code behind
  // "metadata size exceeds limit".
  grpc::Status ToStatus() const;

 private:
  std::vector<FieldViolation> list_;
};

// A double for a message: up to 10 significant digits ("6.5e+08", "-0.0001").
std::string FormatNumber(double value);

// "prefix.field" with the usual care for empty parts.
std::string JoinFieldPath(std::string_view prefix, std::string_view field);

grpc::Status InvalidArgument(std::string field, std::string description);
// RESOURCE_EXHAUSTED "<limit>: <description>" with a QuotaFailure whose
// subject is `limit`.
grpc::Status ResourceExhausted(std::string limit, std::string description);

// A solver/convert Status from a library boundary -> grpc::Status (the codes
// share gRPC's numbering). InvalidArgument statuses get `prefix` on their field
// path and a BadRequest detail.
grpc::Status ToGrpcStatus(const Status& status, std::string_view prefix);

}  // namespace swingplate::service
