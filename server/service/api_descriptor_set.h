// ApiDescriptorSet(): the serialized google.protobuf.FileDescriptorSet of
// every file the server describes through reflection (swingplate.v1 with its
// imports, google.rpc, grpc.health.v1, grpc.reflection.v1 / v1alpha), built by
// protoc with --include_source_info from the same .proto files as the
// generated code, so it keeps the proto comments (units, defaults) that
// generated code drops. Generated and embedded at build time
// (proto/CMakeLists.txt).
//
// Thread safety: returns a view of constant data.
#pragma once

#include <string_view>

namespace swingplate {

std::string_view ApiDescriptorSet();

}  // namespace swingplate
