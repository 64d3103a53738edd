#include "call_auth.h"

#include "bearer_token.h"

namespace swingplate::dashboard {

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
    if (auto why = cli::TokenProblem(token)) {
      *problem = "the token " + *why;
      return nullptr;
    }
  }
  auto context = std::make_unique<grpc::ClientContext>();
  if (!token.empty()) context->AddMetadata("authorization", "Bearer " + token);
  return context;
}

}  // namespace swingplate::dashboard
