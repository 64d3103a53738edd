// FieldReflection (internal to server/convert): dotted field paths over
// protobuf messages, via descriptors and reflection. A scenario path is a chain
// of singular fields: every step but the last a message field, the last a
// numeric scalar (double, float, int32/64, uint32/64). Shared by field_paths.cc
// (sweep axes, sensitivities) and message_rules.cc (finite and range checks),
// so that both read a field the same way.
//
// Thread safety: stateless functions; descriptors are immutable.
#pragma once

#include <google/protobuf/descriptor.h>
#include <google/protobuf/message.h>

#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "status/status.h"

namespace swingplate::convert {

using FieldChain = std::vector<const google::protobuf::FieldDescriptor*>;

bool IsNumericField(const google::protobuf::FieldDescriptor& field);

// "\"text\"" for error messages. (Built by appending: g++ 12 reports a false
// -Wrestrict for `"\"" + std::string(...)`.)
std::string Quoted(std::string_view text);  // = Excerpt(): quoted, escaped, cut at 64 bytes

// Resolves `path` in `type`. InvalidArgument(field_name_for_errors, rule) when a
// segment is unknown, repeated, or the leaf is not a numeric scalar.
Result<FieldChain> ResolveNumericPath(const google::protobuf::Descriptor& type,
                                      std::string_view path,
                                      std::string_view field_name_for_errors);

// The leaf value if every message on the chain and the leaf itself are set.
std::optional<double> ReadIfSet(const google::protobuf::Message& message, const FieldChain& chain);

// A singular numeric field's value (its default when unset).
double ReadNumber(const google::protobuf::Message& message,
                  const google::protobuf::FieldDescriptor& field);

// One element of a repeated numeric field.
double ReadRepeatedNumber(const google::protobuf::Message& message,
                          const google::protobuf::FieldDescriptor& field, int index);

// Sets the leaf, creating parent messages (which selects oneof branches).
// Integer fields require an integral value within the type's range.
Status WriteNumber(google::protobuf::Message* message, const FieldChain& chain, double value,
                   std::string_view field_name_for_errors);

// Calls visit(path, field, value) for every set singular numeric field, depth
// first in field-number order; stops at and returns the first non-OK Status.
using NumberVisitor = std::function<Status(
    const std::string& path, const google::protobuf::FieldDescriptor& field, double value)>;
Status ForEachSetNumber(const google::protobuf::Message& message, const NumberVisitor& visit);

}  // namespace swingplate::convert
