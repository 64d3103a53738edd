// Which bearer token a gateway call carries to the server: the one the page
// sends (the browser keeps it in its session storage only, and sends it as
// the HTTP `Authorization: Bearer ...` header), else the token configured
// for the gateway (--token, --token-file or $SWINGPLATE_TOKEN, resolved as
// the CLI does: client/cpp/bearer_token.h), else none.
// It is forwarded as gRPC `authorization: Bearer ...` metadata.
//
// Thread safety: pure functions.
#pragma once

#include <grpcpp/grpcpp.h>

#include <memory>
#include <optional>
#include <string>
#include <string_view>

namespace swingplate::dashboard {

// The ClientContext for one call: `browser_authorization` is the request's
// Authorization header ("" if none; must be "Bearer <token>");
// `gateway_token` the configured one. nullopt + `problem` set when the
// browser's header is malformed.
std::unique_ptr<grpc::ClientContext> MakeCallContext(std::string_view browser_authorization,
                                                     const std::string& gateway_token,
                                                     std::string* problem);

}  // namespace swingplate::dashboard
