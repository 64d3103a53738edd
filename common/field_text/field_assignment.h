// Field assignments from text: "model.link2.length_m" and "1.0001", or
// "solver.integrator" and "INTEGRATOR_DORMAND_PRINCE_45", or "x.flag" and
// "true". The value becomes a JSON fragment ({"model":{"link2":{"length_m":
// 1.0001}}}) parsed by protobuf's JSON parser and merged into the message, so
// every field kind the proto JSON mapping knows is settable by the same rules
// in every tool: a JSON number stays a number, true/false/null stay literals,
// anything else is a JSON string (enum names, strings, "NaN", "Infinity").
//
// Thread safety: pure functions.
#pragma once

#include <google/protobuf/message.h>

#include <optional>
#include <string>
#include <string_view>

#include "status/status.h"

namespace swingplate::field_text {

// {"a":{"b":{"c":VALUE}}} for "a.b.c"; nullopt if `path` is not
// dot-separated field names.
std::optional<std::string> JsonFragment(std::string_view path, std::string_view value);

// Merges path=value into `message`. Errors are InvalidArgument naming
// `flag` (e.g. "--set") and the assignment.
Status MergeFieldValue(std::string_view path, std::string_view value,
                       google::protobuf::Message* message, const std::string& flag);

}  // namespace swingplate::field_text
