#include "status/status.h"

#include <cstdio>
#include <cstdlib>
#include <string>

namespace swingplate {

Status Status::FromCode(StatusCode code, std::string msg) {
  if (code == StatusCode::kOk) {
    return Internal("Status::FromCode(kOk, \"" + msg + "\"): an error code was expected");
  }
  return Status(code, std::move(msg));
}

Status Status::InvalidArguments(std::vector<FieldProblem> problems) {
  if (problems.empty()) return Internal("Status::InvalidArguments with no problem");
  std::string message = problems.front().field + ": " + problems.front().rule;
  if (problems.size() > 1) message += " (and " + std::to_string(problems.size() - 1) + " more)";
  Status s(StatusCode::kInvalidArgument, std::move(message));
  s.problems_ = std::move(problems);
  return s;
}

const std::string& Status::field() const {
  static const std::string kNone;
  return problems_.empty() ? kNone : problems_.front().field;
}

const std::string& Status::rule() const {
  static const std::string kNone;
  return problems_.empty() ? kNone : problems_.front().rule;
}

std::string Status::ToString() const {
  if (ok()) return "OK";
  return message_;
}

namespace status_internal {

void DieOnErrorValue(const Status& status) {
  std::fprintf(stderr, "Result::value() on an error: %s\n", status.ToString().c_str());
  std::abort();
}

Status OkStatusInResult() {
  return Status::Internal("a Result was constructed from an OK Status (no value)");
}

}  // namespace status_internal
}  // namespace swingplate
