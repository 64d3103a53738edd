// Status and Result<T>: the error values returned at every library boundary of
// the project (solver, converter, job stores, service helpers).
//
// Modelled on LevelDB's Status and Abseil's StatusOr: a Status is either OK or
// carries a code and a human-readable message; an invalid input also names the
// offending field and the rule it broke. Nothing throws across a library
// boundary: a failure is a value the caller must look at. Both types are
// [[nodiscard]], so a dropped error is a compiler warning.
//
// Codes: the canonical error space shared by Abseil and gRPC (same names and
// numbers), so that any layer can map a Status to its own transport's code in
// one line without this header knowing any transport.
//
// Misuse fails loudly: Result<T>::value() (and * and ->) on an error Result
// aborts with the error's message instead of reading an empty optional, and a
// Result constructed from an OK Status holds an Internal error, never a
// missing value that claims success.
//
// Thread safety: plain values; distinct objects may be used from different
// threads, one object like any standard value type.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace swingplate {

// One problem of an input: the field it is in and the rule it broke.
struct FieldProblem {
  std::string field;  // e.g. "model.link2.length_m"
  std::string rule;   // e.g. "must be > 0"
};

// The canonical codes (absl::StatusCode, grpc::StatusCode).
enum class StatusCode : int {
  kOk = 0,
  kCancelled = 1,
  kUnknown = 2,
  kInvalidArgument = 3,
  kDeadlineExceeded = 4,
  kNotFound = 5,
  kAlreadyExists = 6,
  kPermissionDenied = 7,
  kResourceExhausted = 8,
  kFailedPrecondition = 9,
  kAborted = 10,
  kOutOfRange = 11,
  kUnimplemented = 12,
  kInternal = 13,
  kUnavailable = 14,
  kDataLoss = 15,
  kUnauthenticated = 16,
};

class [[nodiscard]] Status {
 public:
  Status() = default;  // OK

  static Status Ok() { return Status(); }
  // `field` names the offending input (a parameter, a field path), `rule` what
  // it must satisfy ("must be > 0"); the message combines both.
  static Status InvalidArgument(std::string field, std::string rule) {
    Status s(StatusCode::kInvalidArgument, field + ": " + rule);
    s.problems_.push_back({std::move(field), std::move(rule)});
    return s;
  }
  // Several problems of one input at once (collect them with ProblemList,
  // status/problem_list.h). The first is field()/rule(); the message is the
  // first's "field: rule" and "(and N more)". An empty list gives Internal.
  static Status InvalidArguments(std::vector<FieldProblem> problems);
  static Status FailedPrecondition(std::string msg) {
    return Status(StatusCode::kFailedPrecondition, std::move(msg));
  }
  static Status Internal(std::string msg) { return Status(StatusCode::kInternal, std::move(msg)); }
  static Status Cancelled(std::string msg) {
    return Status(StatusCode::kCancelled, std::move(msg));
  }
  static Status ResourceExhausted(std::string msg) {
    return Status(StatusCode::kResourceExhausted, std::move(msg));
  }
  static Status NotFound(std::string msg) { return Status(StatusCode::kNotFound, std::move(msg)); }
  static Status Unavailable(std::string msg) {
    return Status(StatusCode::kUnavailable, std::move(msg));
  }
  static Status DataLoss(std::string msg) { return Status(StatusCode::kDataLoss, std::move(msg)); }
  static Status PermissionDenied(std::string msg) {
    return Status(StatusCode::kPermissionDenied, std::move(msg));
  }
  static Status Unauthenticated(std::string msg) {
    return Status(StatusCode::kUnauthenticated, std::move(msg));
  }
  static Status DeadlineExceeded(std::string msg) {
    return Status(StatusCode::kDeadlineExceeded, std::move(msg));
  }
  // Any code but kOk (kOk gives an Internal error: an OK status has no message).
  static Status FromCode(StatusCode code, std::string msg);

  bool ok() const { return code_ == StatusCode::kOk; }
  StatusCode code() const { return code_; }
  const std::string& message() const { return message_; }
  // Only set by InvalidArgument(s): the (first) field and the violated rule.
  const std::string& field() const;
  const std::string& rule() const;
  // Every (field, rule) of an InvalidArgument(s) status, in order; empty for
  // other statuses and for an InvalidArgument made by FromCode.
  const std::vector<FieldProblem>& problems() const { return problems_; }

  std::string ToString() const;

 private:
  Status(StatusCode code, std::string msg) : code_(code), message_(std::move(msg)) {}

  StatusCode code_ = StatusCode::kOk;
  std::string message_;
  std::vector<FieldProblem> problems_;
};

namespace status_internal {
// Prints "Result::value() on an error: <message>" to stderr and aborts.
[[noreturn]] void DieOnErrorValue(const Status& status);
Status OkStatusInResult();
}  // namespace status_internal

// Result<T>: a T or a non-OK Status (an expected-style value; C++20 has no
// std::expected).
template <typename T>
class [[nodiscard]] Result {
 public:
  Result(T value) : value_(std::move(value)) {}  // NOLINT: implicit by design
  // An OK `status` is a programming error: it becomes an Internal error.
  Result(Status status)  // NOLINT: implicit by design
      : status_(status.ok() ? status_internal::OkStatusInResult() : std::move(status)) {}

  bool ok() const { return status_.ok(); }
  const Status& status() const { return status_; }

  // The value; aborts (with the error's message) when !ok().
  const T& value() const& { return Checked(); }
  T& value() & { return Checked(); }
  T&& value() && { return std::move(Checked()); }
  const T& operator*() const& { return Checked(); }
  T& operator*() & { return Checked(); }
  T&& operator*() && { return std::move(Checked()); }
  const T* operator->() const { return &Checked(); }
  T* operator->() { return &Checked(); }

 private:
  const T& Checked() const {
    if (!value_.has_value()) status_internal::DieOnErrorValue(status_);
    return *value_;
  }
  T& Checked() {
    if (!value_.has_value()) status_internal::DieOnErrorValue(status_);
    return *value_;
  }

  Status status_;
  std::optional<T> value_;
};

}  // namespace swingplate
