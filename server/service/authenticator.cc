#include "service/authenticator.h"

#include <algorithm>

namespace swingplate::service {
namespace {

constexpr std::string_view kBearer = "Bearer ";

// Compares every byte whatever the first difference, so the time a guess
// takes does not tell how much of it was right.
bool SameSecret(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  unsigned char diff = 0;
  for (size_t i = 0; i < a.size(); ++i) diff |= static_cast<unsigned char>(a[i] ^ b[i]);
  return diff == 0;
}

grpc::Status Unauthenticated(const std::string& why) {
  return grpc::Status(grpc::StatusCode::UNAUTHENTICATED, why);
}

// The host of a gRPC listen address: "h:p" -> "h", "[v6]:p" -> "v6".
std::string_view ListenHost(std::string_view listen) {
  if (!listen.empty() && listen.front() == '[') {
    const size_t close = listen.find(']');
    return close == std::string_view::npos ? listen : listen.substr(1, close - 1);
  }
  const size_t colon = listen.rfind(':');
  return colon == std::string_view::npos ? listen : listen.substr(0, colon);
}

bool IsLoopback(std::string_view listen) {
  if (listen.substr(0, 5) == "unix:" || listen.substr(0, 14) == "unix-abstract:") return true;
  const std::string_view host = ListenHost(listen);
  return host == "localhost" || host == "::1" || host.substr(0, 4) == "127.";
}

}  // namespace

Result<std::unique_ptr<Authenticator>> Authenticator::Create(const AuthOptions& options) {
  std::unique_ptr<Authenticator> auth(new Authenticator());
  if (!options.token_file.empty()) {
    Result<std::vector<TokenEntry>> tokens = ReadTokenFile(options.token_file);
    if (!tokens.ok()) return tokens.status();
    auth->tokens_ = std::move(tokens).value();
  }
  auth->client_certificates_ = options.client_certificates;
  auth->admins_ = options.admins;
  return auth;
}

bool Authenticator::IsAdmin(std::string_view name) const {
  return std::find(admins_.begin(), admins_.end(), name) != admins_.end();
}

grpc::Status Authenticator::Authenticate(const grpc::ServerContextBase& context,
                                         Principal* principal) const {
  if (!enabled()) {
    *principal = Principal{"", true};
    return grpc::Status::OK;
  }
  const auto& metadata = context.client_metadata();
  const auto header = metadata.find("authorization");
  if (header != metadata.end() && !tokens_.empty()) {
    const std::string_view value(header->second.data(), header->second.size());
    if (value.substr(0, kBearer.size()) != kBearer) {
      return Unauthenticated("authorization: expected 'Bearer <token>'");
    }
    const std::string_view token = value.substr(kBearer.size());
    const TokenEntry* match = nullptr;
    for (const TokenEntry& entry : tokens_) {
      if (SameSecret(entry.token, token)) match = &entry;
    }
    if (match == nullptr) return Unauthenticated("authorization: unknown bearer token");
    *principal = Principal{match->principal, match->admin || IsAdmin(match->principal)};
    return grpc::Status::OK;
  }
  if (client_certificates_) {
    const std::shared_ptr<const grpc::AuthContext> auth = context.auth_context();
    const std::vector<grpc::string_ref> identity =
        auth ? auth->GetPeerIdentity() : std::vector<grpc::string_ref>();
    if (auth && auth->IsPeerAuthenticated() && !identity.empty() && !identity.front().empty()) {
      const std::string name(identity.front().data(), identity.front().size());
      *principal = Principal{name, IsAdmin(name)};
      return grpc::Status::OK;
    }
    if (tokens_.empty()) return Unauthenticated("a verified client certificate is required");
  }
  return Unauthenticated("authorization: send 'authorization: Bearer <token>' metadata");
}

bool MayAccess(const Principal& principal, std::string_view owner) {
  return principal.admin || (!owner.empty() && owner == principal.name);
}

Status CheckExposure(const std::string& listen, bool authenticated, bool allow_unauthenticated) {
  if (authenticated || allow_unauthenticated || IsLoopback(listen)) return Status::Ok();
  return Status::FailedPrecondition(
      "refusing to listen on " + listen +
      " without authentication: every client that reaches it could read and cancel every job. "
      "Give --token-file (bearer tokens) or --tls-client-ca (client certificates), listen on a "
      "loopback address, or pass --allow-unauthenticated if the network itself is trusted "
      "(docs/security.md)");
}

}  // namespace swingplate::service
