// What --db names: a SQLite file (a path, or "sqlite:PATH") or a PostgreSQL
// database (a libpq URI, "postgresql://..." or "postgres://..."), and the
// URI's redacted form, the only one that may appear in logs, errors and
// replies: a password in the user part or in a "password=" parameter is
// replaced by "***".
#pragma once

#include <string>
#include <string_view>

#include "status/status.h"

namespace swingplate::service {

struct DbTarget {
  enum class Kind { kSqlite, kPostgres };
  Kind kind = Kind::kSqlite;
  std::string location;  // SQLite: the file's path; PostgreSQL: the URI as given
  std::string shown;     // what logs and errors show: the path, or the redacted URI
};

// INVALID_ARGUMENT (field "db") for an empty value or "sqlite:" without a path.
Result<DbTarget> ParseDbTarget(std::string_view flag);

// `uri` with its passwords replaced by "***" (anything else unchanged).
std::string RedactDbUri(std::string_view uri);

// `text` with every occurrence of `secret` replaced by "***" (a message from
// the database client library could, in principle, quote it).
std::string Scrub(std::string text, std::string_view secret);

}  // namespace swingplate::service
