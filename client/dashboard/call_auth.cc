#include "call_auth.h"

namespace swingplate::dashboard {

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

std::unique_ptr<grpc::ClientContext> MakeCallContext(std::string_view browser_authorization,
                                                     const std::string& gateway_token,
                                                     std::string* problem) {
  std::string token = gateway_token;
  if (!browser_authorization.empty()) {
    constexpr std::string_view kScheme = "Bearer ";
    if (browser_authorization.substr(0, kScheme.size()) != kScheme) {
      *problem = "must be 'Bearer <token>'";
      return nullptr;
    }
    token = std::string(browser_authorization.substr(kScheme.size()));
    if (auto why = TokenProblem(token)) {
      *problem = "the token " + *why;
      return nullptr;
    }
  }
  auto context = std::make_unique<grpc::ClientContext>();
  if (!token.empty()) context->AddMetadata("authorization", "Bearer " + token);
  return context;
}

}  // namespace swingplate::dashboard
