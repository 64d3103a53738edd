#include "service/db_target.h"

namespace swingplate::service {
namespace {

constexpr std::string_view kSqlitePrefix = "sqlite:";
constexpr std::string_view kMask = "***";

bool StartsWith(std::string_view s, std::string_view prefix) {
  return s.substr(0, prefix.size()) == prefix;
}

// The URI's "user:password@" part: libpq ends it at the first '@' before
// the first '/'; the last '@' there is taken so that an unencoded '@' in a
// password is masked too (more is masked, never less).
std::string RedactUserInfo(std::string_view uri) {
  const size_t scheme_end = uri.find("://");
  if (scheme_end == std::string_view::npos) return std::string(uri);
  const size_t start = scheme_end + 3;
  const size_t path = uri.find('/', start);
  const std::string_view authority =
      uri.substr(start, path == std::string_view::npos ? std::string_view::npos : path - start);
  const size_t at = authority.rfind('@');
  if (at == std::string_view::npos) return std::string(uri);
  const size_t colon = authority.substr(0, at).find(':');
  if (colon == std::string_view::npos) return std::string(uri);
  std::string out(uri.substr(0, start + colon + 1));
  out += kMask;
  out += uri.substr(start + at);
  return out;
}

// "password=VALUE" parameters (after '?' or '&') up to the next '&'.
std::string RedactPasswordParameters(std::string text) {
  constexpr std::string_view kKey = "password=";
  size_t pos = text.find('?');
  while (pos != std::string::npos && pos < text.size()) {
    const size_t key = pos + 1;
    if (text.compare(key, kKey.size(), kKey) == 0) {
      const size_t value = key + kKey.size();
      const size_t end = text.find('&', value);
      text.replace(value, (end == std::string::npos ? text.size() : end) - value, kMask);
    }
    pos = text.find('&', key);
  }
  return text;
}

}  // namespace

Result<DbTarget> ParseDbTarget(std::string_view flag) {
  DbTarget target;
  if (StartsWith(flag, "postgresql://") || StartsWith(flag, "postgres://")) {
    target.kind = DbTarget::Kind::kPostgres;
    target.location = std::string(flag);
    target.shown = RedactDbUri(flag);
    return target;
  }
  if (StartsWith(flag, kSqlitePrefix)) flag.remove_prefix(kSqlitePrefix.size());
  if (flag.empty()) {
    return Status::InvalidArgument(
        "db", "is empty: give a SQLite file (PATH or sqlite:PATH) or a postgresql:// URI");
  }
  target.location = std::string(flag);
  target.shown = target.location;
  return target;
}

std::string RedactDbUri(std::string_view uri) {
  return RedactPasswordParameters(RedactUserInfo(uri));
}

std::string Scrub(std::string text, std::string_view secret) {
  if (secret.empty()) return text;
  for (size_t pos = text.find(secret); pos != std::string::npos;
       pos = text.find(secret, pos + kMask.size())) {
    text.replace(pos, secret.size(), kMask);
  }
  return text;
}

}  // namespace swingplate::service
