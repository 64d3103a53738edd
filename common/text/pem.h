// PEM shape checks for TLS files: gRPC reports a file that holds no
// certificate or key only as a server that does not start ("cannot listen")
// or a channel that never connects, without naming the file; the server and
// the clients check the shape first and name the file that is wrong.
//
// Thread safety: pure functions.
#pragma once

#include <string_view>

namespace swingplate {

// Whether `text` holds a PEM block ("-----BEGIN <label>-----") whose label
// ends with `label`: "CERTIFICATE", or "PRIVATE KEY" (which also accepts
// "RSA PRIVATE KEY" and "EC PRIVATE KEY").
bool HasPemBlock(std::string_view text, std::string_view label);

}  // namespace swingplate
