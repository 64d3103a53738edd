// Number formatting for machine-readable output: the shortest decimal text
// that reads back as the same double (std::to_chars), so CSV and JSON written
// by the client round-trip bit for bit.
//
// Thread safety: pure functions.
#pragma once

#include <charconv>
#include <string>

namespace swingplate::cli {

inline std::string FormatDouble(double value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

}  // namespace swingplate::cli
