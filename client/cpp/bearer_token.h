// The bearer token a client sends (docs/security.md): from --token, else
// --token-file (its first line), else $SWINGPLATE_TOKEN; the CLI and the
// dashboard gateway resolve it the same way. CreateChannel
// (channel_factory.h) adds it to every call as `authorization: Bearer TOKEN`
// metadata: plain metadata, not gRPC call credentials, because gRPC refuses
// call credentials on insecure channels and a loopback server may well be
// plaintext. Prefer --token-file or the environment to --token: a flag's value
// is visible to every user of the machine in the process list.
//
// Thread safety: pure functions (ResolveToken reads the environment).
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "cli_result.h"

namespace swingplate::cli {

inline constexpr size_t kMaxTokenBytes = 4096;
inline constexpr const char* kTokenEnvironment = "SWINGPLATE_TOKEN";

// The rule a token breaks (printable ASCII without spaces, 1 to
// kMaxTokenBytes bytes), or nullopt when it is fine. Never quotes the token.
std::optional<std::string> TokenProblem(std::string_view token);

// The token to send: "" for none. Trailing spaces and CR are dropped.
CliResult<std::string> ResolveToken(const std::string& flag, const std::string& file);

}  // namespace swingplate::cli
