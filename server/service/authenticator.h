// Authenticator: who is calling (docs/security.md). Every handler of
// SimulationService and JobService asks it first; a call it refuses ends with
// UNAUTHENTICATED before anything else happens. grpc.health.v1 and server
// reflection stay open (probes and tools carry no credentials; they disclose
// no job).
//
// Three modes, by the server's flags:
// - bearer tokens (--token-file, token_file.h): the call's
//   `authorization: Bearer TOKEN` metadata names the principal;
// - client certificates (--tls-client-ca): the TLS handshake already required
//   and verified a certificate; its identity (gRPC's peer identity: the
//   subject alternative names if there are any, else the subject CN; the
//   first one) is the principal. With a token file too, a call that sends a
//   token is its token's principal, one without is its certificate's;
// - neither: every call is the unnamed principal "" with admin rights, as
//   before authentication existed. The server allows this only on loopback
//   addresses unless --allow-unauthenticated (CheckExposure).
// Admins (the token file's `admin` flag, or --admin NAME) see and cancel every
// job; everyone else only their own (MayAccess).
//
// Thread safety: immutable after Create(); Authenticate() from any thread.
#pragma once

#include <grpcpp/grpcpp.h>

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "service/token_file.h"
#include "status/status.h"

namespace swingplate::service {

struct Principal {
  std::string name;  // "" in unauthenticated mode
  bool admin = false;
};

struct AuthOptions {
  std::string token_file;            // empty: no bearer tokens
  bool client_certificates = false;  // TLS requires and verifies client certificates
  std::vector<std::string> admins;   // principals with admin rights besides the file's
};

class Authenticator {
 public:
  static Result<std::unique_ptr<Authenticator>> Create(const AuthOptions& options);

  // False in unauthenticated mode.
  bool enabled() const { return !tokens_.empty() || client_certificates_; }
  // The caller's principal, or UNAUTHENTICATED (the message never contains
  // what the client sent).
  grpc::Status Authenticate(const grpc::ServerContextBase& context, Principal* principal) const;

 private:
  Authenticator() = default;
  bool IsAdmin(std::string_view name) const;

  std::vector<TokenEntry> tokens_;
  bool client_certificates_ = false;
  std::vector<std::string> admins_;
};

// Whether `principal` may see and act on a job owned by `owner` (jobs stored
// before ownership existed have owner "": only admins, and so every caller in
// unauthenticated mode, see them).
bool MayAccess(const Principal& principal, std::string_view owner);

// Refuses a non-loopback `listen` address (anything but 127.0.0.0/8, ::1,
// localhost, unix:) when `authenticated` is false, unless
// `allow_unauthenticated`.
Status CheckExposure(const std::string& listen, bool authenticated, bool allow_unauthenticated);

}  // namespace swingplate::service
