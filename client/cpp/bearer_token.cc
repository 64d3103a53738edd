#include "bearer_token.h"

#include <cstdlib>
#include <fstream>

namespace swingplate::cli {

std::optional<std::string> TokenProblem(std::string_view token) {
  if (token.empty()) return "must not be empty";
  if (token.size() > kMaxTokenBytes) {
    return "longer than " + std::to_string(kMaxTokenBytes) + " bytes";
  }
  for (char c : token) {
    if (c <= 0x20 || c >= 0x7f) return "only printable ASCII without spaces is allowed";
  }
  return std::nullopt;
}

CliResult<std::string> ResolveToken(const std::string& flag, const std::string& file) {
  std::string token;
  std::string source = "--token";
  if (!flag.empty()) {
    token = flag;
  } else if (!file.empty()) {
    std::ifstream in(file);
    if (!in) return InputError("--token-file: cannot read '" + file + "'");
    std::getline(in, token);
    source = "--token-file " + file;
  } else if (const char* env = std::getenv(kTokenEnvironment)) {
    token = env;
    source = std::string("$") + kTokenEnvironment;
  }
  while (!token.empty() && (token.back() == '\r' || token.back() == ' ')) token.pop_back();
  if (token.empty()) {
    if (!file.empty()) return InputError(source + ": the first line holds no token");
    return token;
  }
  if (auto why = TokenProblem(token)) return UsageError("the token of " + source + ": " + *why);
  return token;
}

}  // namespace swingplate::cli
