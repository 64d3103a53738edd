// Server-Sent Events framing (the WHATWG HTML "server-sent events" format):
// one event is optional "id:" and "event:" lines, one "data:" line per line
// of the payload, and a blank line. The gateway writes each event as one
// HTTP chunk, so a browser's reader sees whole events as they are produced.
//
// Thread safety: pure functions.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace swingplate::dashboard {

// `event` must be a name without CR/LF (the gateway's own names only);
// `data` may hold any text: each of its lines (split at LF, CR or CRLF)
// becomes its own "data:" line, which a browser joins back with LF.
std::string SseEvent(std::string_view event, std::string_view data,
                     std::optional<uint64_t> id = std::nullopt);

// A comment line: ignored by browsers, keeps proxies from timing out idle streams.
std::string SseComment(std::string_view text);

}  // namespace swingplate::dashboard
