// Excerpt: how client-supplied text (a job id, a field path, a channel name,
// a preset) appears in an error message: quoted, with control and non-ASCII
// bytes escaped, and cut to a bounded length with the cut marked. Every
// message that echoes what a client sent goes through it, so a 1 MB job id
// never comes back as a 1 MB status message (standard clients then report
// "metadata size exceeds limit" instead of the real error).
//
// Thread safety: a pure function.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace swingplate {

// The longest client text quoted in a message, in bytes before escaping.
inline constexpr size_t kExcerptBytes = 64;

// "\"abc\"" for "abc"; "\"abcdef\"... (1048576 bytes)" when longer than
// `max_bytes`; bytes outside printable ASCII as \xNN.
std::string Excerpt(std::string_view client_text, size_t max_bytes = kExcerptBytes);

}  // namespace swingplate
