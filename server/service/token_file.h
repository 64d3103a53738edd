// The server's token file (--token-file): which bearer token belongs to which
// principal (docs/security.md). One entry per line:
//
//   # comment (and blank lines) ignored
//   TOKEN PRINCIPAL            a token and the principal it authenticates
//   TOKEN PRINCIPAL admin      ... who also sees and cancels every job
//
// fields separated by spaces or tabs. A token is 16 to 4096 printable ASCII
// characters without spaces (what fits an `authorization: Bearer` header); a
// principal 1 to 128 of them. A token may appear once; a principal may have
// several tokens (rotation: add the new one, move clients, remove the old).
// Errors name the file and the line, never the token itself: the file is a
// secret and its errors end up in logs.
//
// Thread safety: pure functions.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "status/status.h"

namespace swingplate::service {

struct TokenEntry {
  std::string token;
  std::string principal;
  bool admin = false;
};

inline constexpr size_t kMinTokenBytes = 16, kMaxTokenBytes = 4096, kMaxPrincipalBytes = 128;

// Parses the file's text; `path` only names the file in errors.
Result<std::vector<TokenEntry>> ParseTokenFile(std::string_view text, const std::string& path);
// Reads and parses the file.
Result<std::vector<TokenEntry>> ReadTokenFile(const std::string& path);

}  // namespace swingplate::service
