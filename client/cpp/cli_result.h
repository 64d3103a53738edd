// CliError / CliResult<T>: the error value every command-line library
// function returns (errors are values; nothing here throws across files).
// A CliError carries the process exit code it maps to and a message for the
// user, so main() only prints and exits.
//
// Thread safety: plain values; distinct objects may be used from any thread.
#pragma once

#include <string>
#include <string_view>
#include <utility>
#include <variant>

namespace swingplate::cli {

// Distinct exit codes, so scripts and container probes can tell a
// connection problem from a rejected request (documented in `swingplate --help`).
enum class ExitCode : int {
  kOk = 0,
  kFailure = 1,      // health: NOT_SERVING; a job that failed; other failures
  kUsage = 2,        // invalid command-line flags
  kInput = 2,        // an unreadable or invalid local input file (as swingplate-solve)
  kRunStatus = 3,    // `run`: the run ended, but not OK (friction locking, no convergence, a
                     // limit): the summary is printed; the same code as swingplate-solve's
  kUnreachable = 4,  // no connection to the server (UNAVAILABLE)
  kDeadline = 5,     // no answer within the deadline (DEADLINE_EXCEEDED)
  kRejected = 6,     // the server rejected the request (INVALID_ARGUMENT, NOT_FOUND, ...)
  kLimit = 7,        // a server limit was exceeded (RESOURCE_EXHAUSTED)
  kServerError = 8,  // any other server-side error (INTERNAL, UNKNOWN, CANCELLED, ...)
};

struct CliError {
  ExitCode code = ExitCode::kFailure;
  std::string message;
};

// 'text', for messages (appended piecewise: GCC 12 warns falsely, -Wrestrict,
// on "literal" + std::string temporaries).
inline std::string Quote(std::string_view text) {
  std::string quoted;
  quoted.reserve(text.size() + 2);
  quoted += '\'';
  quoted.append(text);
  quoted += '\'';
  return quoted;
}

inline CliError InputError(std::string message) { return {ExitCode::kInput, std::move(message)}; }
inline CliError UsageError(std::string message) { return {ExitCode::kUsage, std::move(message)}; }

// A T or a CliError (C++20 has no std::expected).
template <typename T>
class CliResult {
 public:
  CliResult(T value) : value_(std::move(value)) {}         // NOLINT: implicit by design
  CliResult(CliError error) : value_(std::move(error)) {}  // NOLINT

  bool ok() const { return std::holds_alternative<T>(value_); }
  const CliError& error() const { return std::get<CliError>(value_); }
  T& value() { return std::get<T>(value_); }
  const T& value() const { return std::get<T>(value_); }
  T& operator*() { return value(); }
  const T& operator*() const { return value(); }
  T* operator->() { return &value(); }
  const T* operator->() const { return &value(); }

 private:
  std::variant<T, CliError> value_;
};

// For functions that return nothing on success.
struct Done {};
using CliStatus = CliResult<Done>;
inline CliStatus Success() { return Done{}; }

}  // namespace swingplate::cli
