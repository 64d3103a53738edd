#include "convert/field_reflection.h"

#include <cmath>
#include <cstdint>
#include <limits>

#include "text/excerpt.h"

namespace swingplate::convert {

using google::protobuf::Descriptor;
using google::protobuf::FieldDescriptor;
using google::protobuf::Message;
using google::protobuf::Reflection;

bool IsNumericField(const FieldDescriptor& field) {
  switch (field.cpp_type()) {
    case FieldDescriptor::CPPTYPE_DOUBLE:
    case FieldDescriptor::CPPTYPE_FLOAT:
    case FieldDescriptor::CPPTYPE_INT32:
    case FieldDescriptor::CPPTYPE_INT64:
    case FieldDescriptor::CPPTYPE_UINT32:
    case FieldDescriptor::CPPTYPE_UINT64:
      return true;
    default:
      return false;
  }
}

std::string Quoted(std::string_view text) { return Excerpt(text); }

Result<FieldChain> ResolveNumericPath(const Descriptor& type, std::string_view path,
                                      std::string_view field_name_for_errors) {
  const std::string name(field_name_for_errors.empty() ? path : field_name_for_errors);
  const std::string quoted = Quoted(path);
  if (path.empty()) return Status::InvalidArgument(name, "empty field path");
  FieldChain chain;
  const Descriptor* current = &type;
  std::string_view rest = path;
  while (true) {
    const size_t dot = rest.find('.');
    const std::string segment(rest.substr(0, dot));
    if (current == nullptr) {
      return Status::InvalidArgument(
          name, quoted + " is not a field path: \"" + chain.back()->name() + "\" has no fields");
    }
    const FieldDescriptor* field = current->FindFieldByName(segment);
    if (field == nullptr) {
      return Status::InvalidArgument(name, "unknown field " + quoted + ": " + current->name() +
                                               " has no field " + Excerpt(segment));
    }
    if (field->is_repeated()) {
      return Status::InvalidArgument(name,
                                     quoted + ": " + Excerpt(segment) + " is a repeated field");
    }
    chain.push_back(field);
    if (dot == std::string_view::npos) break;
    rest = rest.substr(dot + 1);
    current =
        field->cpp_type() == FieldDescriptor::CPPTYPE_MESSAGE ? field->message_type() : nullptr;
  }
  const FieldDescriptor& leaf = *chain.back();
  if (!IsNumericField(leaf)) {
    return Status::InvalidArgument(name, quoted + " is not a numeric field (it is a " +
                                             std::string(leaf.cpp_type_name()) + ")");
  }
  return chain;
}

double ReadNumber(const Message& message, const FieldDescriptor& field) {
  const Reflection& r = *message.GetReflection();
  switch (field.cpp_type()) {
    case FieldDescriptor::CPPTYPE_DOUBLE:
      return r.GetDouble(message, &field);
    case FieldDescriptor::CPPTYPE_FLOAT:
      return r.GetFloat(message, &field);
    case FieldDescriptor::CPPTYPE_INT32:
      return r.GetInt32(message, &field);
    case FieldDescriptor::CPPTYPE_INT64:
      return static_cast<double>(r.GetInt64(message, &field));
    case FieldDescriptor::CPPTYPE_UINT32:
      return r.GetUInt32(message, &field);
    case FieldDescriptor::CPPTYPE_UINT64:
      return static_cast<double>(r.GetUInt64(message, &field));
    default:
      return std::numeric_limits<double>::quiet_NaN();
  }
}

double ReadRepeatedNumber(const Message& message, const FieldDescriptor& field, int index) {
  const Reflection& r = *message.GetReflection();
  switch (field.cpp_type()) {
    case FieldDescriptor::CPPTYPE_DOUBLE:
      return r.GetRepeatedDouble(message, &field, index);
    case FieldDescriptor::CPPTYPE_FLOAT:
      return r.GetRepeatedFloat(message, &field, index);
    case FieldDescriptor::CPPTYPE_INT32:
      return r.GetRepeatedInt32(message, &field, index);
    case FieldDescriptor::CPPTYPE_INT64:
      return static_cast<double>(r.GetRepeatedInt64(message, &field, index));
    case FieldDescriptor::CPPTYPE_UINT32:
      return r.GetRepeatedUInt32(message, &field, index);
    case FieldDescriptor::CPPTYPE_UINT64:
      return static_cast<double>(r.GetRepeatedUInt64(message, &field, index));
    default:
      return std::numeric_limits<double>::quiet_NaN();
  }
}

std::optional<double> ReadIfSet(const Message& message, const FieldChain& chain) {
  const Message* current = &message;
  for (size_t i = 0; i < chain.size(); ++i) {
    const Reflection& r = *current->GetReflection();
    if (!r.HasField(*current, chain[i])) return std::nullopt;
    if (i + 1 < chain.size()) current = &r.GetMessage(*current, chain[i]);
  }
  return ReadNumber(*current, *chain.back());
}

namespace {

// Integral value within [lo, hi] (as doubles; the bounds are exact for 32-bit
// types and the 64-bit ones are capped at 2^63 / 2^64 where doubles are exact).
bool IntegralIn(double v, double lo, double hi) {
  return std::isfinite(v) && std::floor(v) == v && v >= lo && v <= hi;
}

}  // namespace

Status WriteNumber(Message* message, const FieldChain& chain, double value,
                   std::string_view field_name_for_errors) {
  Message* current = message;
  for (size_t i = 0; i + 1 < chain.size(); ++i) {
    current = current->GetReflection()->MutableMessage(current, chain[i]);
  }
  const FieldDescriptor& leaf = *chain.back();
  const Reflection& r = *current->GetReflection();
  const std::string name(field_name_for_errors);
  auto integer_error = [&](const char* range) {
    return Status::InvalidArgument(name, std::string("must be an integer in ") + range);
  };
  switch (leaf.cpp_type()) {
    case FieldDescriptor::CPPTYPE_DOUBLE:
      r.SetDouble(current, &leaf, value);
      break;
    case FieldDescriptor::CPPTYPE_FLOAT:
      r.SetFloat(current, &leaf, static_cast<float>(value));
      break;
    case FieldDescriptor::CPPTYPE_INT32:
      if (!IntegralIn(value, -2147483648.0, 2147483647.0))
        return integer_error("-2147483648..2147483647");
      r.SetInt32(current, &leaf, static_cast<int32_t>(value));
      break;
    case FieldDescriptor::CPPTYPE_INT64:
      if (!IntegralIn(value, -9223372036854775808.0, 9223372036854774784.0))
        return integer_error("the int64 range");
      r.SetInt64(current, &leaf, static_cast<int64_t>(value));
      break;
    case FieldDescriptor::CPPTYPE_UINT32:
      if (!IntegralIn(value, 0.0, 4294967295.0)) return integer_error("0..4294967295");
      r.SetUInt32(current, &leaf, static_cast<uint32_t>(value));
      break;
    case FieldDescriptor::CPPTYPE_UINT64:
      if (!IntegralIn(value, 0.0, 18446744073709549568.0)) return integer_error("the uint64 range");
      r.SetUInt64(current, &leaf, static_cast<uint64_t>(value));
      break;
    default:
      return Status::InvalidArgument(name, "\"" + leaf.full_name() + "\" is not a numeric field");
  }
  return Status::Ok();
}

namespace {

Status VisitSetNumbers(const Message& message, const std::string& prefix,
                       const NumberVisitor& visit) {
  const Descriptor& type = *message.GetDescriptor();
  const Reflection& r = *message.GetReflection();
  for (int i = 0; i < type.field_count(); ++i) {
    const FieldDescriptor& field = *type.field(i);
    if (field.is_repeated() || !r.HasField(message, &field)) continue;
    const std::string path = prefix.empty() ? field.name() : prefix + "." + field.name();
    if (field.cpp_type() == FieldDescriptor::CPPTYPE_MESSAGE) {
      if (Status s = VisitSetNumbers(r.GetMessage(message, &field), path, visit); !s.ok()) return s;
    } else if (IsNumericField(field)) {
      if (Status s = visit(path, field, ReadNumber(message, field)); !s.ok()) return s;
    }
  }
  return Status::Ok();
}

}  // namespace

Status ForEachSetNumber(const Message& message, const NumberVisitor& visit) {
  return VisitSetNumbers(message, "", visit);
}

}  // namespace swingplate::convert
