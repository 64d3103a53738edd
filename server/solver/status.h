// Status: the error value returned at every solver library boundary.
//
// Modelled on LevelDB/abseil: a Status is either OK or carries a code, a
// human-readable message and (for invalid input) the name of the offending
// field. The codes use gRPC's vocabulary so that the service layer maps a solver
// error to a gRPC status in one line. Nothing in the solver throws across its
// public interface.
//
// Thread safety: Status and Result<T> are plain values; distinct objects may be
// used from different threads.
#pragma once

#include <optional>
#include <string>
#include <utility>

namespace swingplate {

// Same numbering as grpc::StatusCode / absl::StatusCode.
enum class StatusCode : int {
  kOk = 0,
  kCancelled = 1,
  kUnknown = 2,
  kInvalidArgument = 3,
  kDeadlineExceeded = 4,
  kNotFound = 5,
  kAlreadyExists = 6,
  kResourceExhausted = 8,
  kFailedPrecondition = 9,
  kAborted = 10,
  kOutOfRange = 11,
  kUnimplemented = 12,
  kInternal = 13,
  kUnavailable = 14,
};

class Status {
 public:
  Status() = default;  // OK

  static Status Ok() { return Status(); }
  // `field` is the scenario field path ("model.link2.length_m"), `rule` what it
  // must satisfy ("must be > 0"); the message combines both.
  static Status InvalidArgument(std::string field, std::string rule) {
    Status s(StatusCode::kInvalidArgument, field + ": " + rule);
    s.field_ = std::move(field);
    s.rule_ = std::move(rule);
    return s;
  }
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

  bool ok() const { return code_ == StatusCode::kOk; }
  StatusCode code() const { return code_; }
  const std::string& message() const { return message_; }
  // Only set for kInvalidArgument: the field path and the violated rule.
  const std::string& field() const { return field_; }
  const std::string& rule() const { return rule_; }

  std::string ToString() const;

 private:
  Status(StatusCode code, std::string msg) : code_(code), message_(std::move(msg)) {}

  StatusCode code_ = StatusCode::kOk;
  std::string message_;
  std::string field_;
  std::string rule_;
};

// Result<T>: a T or a non-OK Status (an expected-style value; C++20 has no
// std::expected).
template <typename T>
class Result {
 public:
  Result(T value) : value_(std::move(value)) {}          // NOLINT: implicit by design
  Result(Status status) : status_(std::move(status)) {}  // NOLINT: implicit by design

  bool ok() const { return status_.ok(); }
  const Status& status() const { return status_; }
  const T& value() const& { return *value_; }
  T& value() & { return *value_; }
  T&& value() && { return std::move(*value_); }
  const T& operator*() const& { return *value_; }
  T& operator*() & { return *value_; }
  const T* operator->() const { return &*value_; }
  T* operator->() { return &*value_; }

 private:
  Status status_;
  std::optional<T> value_;
};

}  // namespace swingplate
