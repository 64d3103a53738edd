#include "status/status.h"

#include <cstdio>
#include <cstdlib>

namespace swingplate {

Status Status::FromCode(StatusCode code, std::string msg) {
  if (code == StatusCode::kOk) {
    return Internal("Status::FromCode(kOk, \"" + msg + "\"): an error code was expected");
  }
  return Status(code, std::move(msg));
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
