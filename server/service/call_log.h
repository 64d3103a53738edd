// Structured log lines (logfmt: key=value pairs, one line per record, on
// stderr), one per finished RPC:
//   ts=2026-12-13T12:00:00.123Z level=info msg=call method=Simulate scenarios=1
//   duration_ms=12.345 status=OK
// plus lifecycle records (listening, draining, job resumed). The level is
// process-wide (--log-level).
//
// Thread safety: all functions may be called from any thread; each record is
// written with one fwrite, so lines never interleave.
#pragma once

#include <grpcpp/support/status.h>

#include <chrono>
#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "status/status.h"

namespace swingplate::service {

enum class LogLevel { kDebug = 0, kInfo, kWarning, kError, kOff };

void SetLogLevel(LogLevel level);
LogLevel GetLogLevel();
// "debug" | "info" | "warning" | "error" | "off"
Result<LogLevel> ParseLogLevel(std::string_view name);

using LogField = std::pair<std::string_view, std::string>;
void Log(LogLevel level, std::string_view message, const std::vector<LogField>& fields);

// Measures one call from construction to Done(), which logs the call record.
class CallRecord {
 public:
  CallRecord(std::string_view method, uint64_t scenarios);
  void set_scenarios(uint64_t scenarios) { scenarios_ = scenarios; }
  void Done(const grpc::Status& status) const;

 private:
  std::string method_;
  uint64_t scenarios_;
  std::chrono::steady_clock::time_point start_;
};

// "OK", "INVALID_ARGUMENT", ...
std::string_view StatusCodeName(grpc::StatusCode code);

}  // namespace swingplate::service
