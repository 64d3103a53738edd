// Server reflection, grpc.reflection.v1 and grpc.reflection.v1alpha, both
// answered by one ReflectionDatabase. gRPC 1.51's C++ library serves only
// v1alpha (buf curl and grpcurl try v1 first) and describes only what is in the
// generated pool without the proto comments; this database is the
// FileDescriptorSet embedded at build time (api_descriptor_set.h), which
// protoc wrote from the same .proto files with their comments, so a
// reflection client sees the units and defaults the proto documents.
//
// The two protocol versions are the same messages under two package names
// (identical field numbers), so the v1alpha service converts through the wire
// format and answers with exactly the v1 bytes.
//
// Answers follow the protocol: file_by_filename, file_containing_symbol
// (messages, fields, enums, enum values, services, methods) and
// file_containing_extension return the file and those of its transitive
// dependencies not yet sent on this stream; all_extension_numbers_of_type;
// list_services (the names given to Create()); NOT_FOUND error responses for
// unknown names (client text echoed only as an excerpt).
//
// Thread safety: a ReflectionDatabase is immutable after Create() and may be
// used by any number of streams at once; each stream's state (the files it
// has sent) belongs to that stream's reactor, whose callbacks gRPC serializes.
#pragma once

#include <google/protobuf/descriptor.h>
#include <grpcpp/grpcpp.h>

#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "grpc/reflection/v1/reflection.pb.h"
#include "status/status.h"

namespace swingplate::service {

class ReflectionDatabase {
 public:
  // Builds the database from ApiDescriptorSet(). `services` are the full
  // names list_services reports; each must be described by the set (so no
  // tool meets a listed service it cannot resolve), else FailedPrecondition.
  static Result<std::unique_ptr<ReflectionDatabase>> Create(std::vector<std::string> services);

  // Answers one request; `sent` holds the names of the files this stream has
  // already sent (dependencies are sent once per stream).
  void Answer(const grpc::reflection::v1::ServerReflectionRequest& request,
              std::set<std::string>* sent,
              grpc::reflection::v1::ServerReflectionResponse* response) const;

  const std::vector<std::string>& services() const { return services_; }
  // The serialized FileDescriptorProto of `file_name` as reflection sends it
  // (with source info); nullptr if unknown.
  const std::string* FileBytes(const std::string& file_name) const;

 private:
  ReflectionDatabase() = default;
  // The file (and its unsent dependencies), or NOT_FOUND naming `what` and `name`.
  void AnswerWithFile(const google::protobuf::FileDescriptor* file, const char* what,
                      const std::string& name, std::set<std::string>* sent,
                      grpc::reflection::v1::ServerReflectionResponse* response) const;
  void AddFileWithDependencies(const google::protobuf::FileDescriptor* file,
                               std::set<std::string>* sent,
                               grpc::reflection::v1::FileDescriptorResponse* out) const;

  google::protobuf::DescriptorPool pool_;
  std::map<std::string, std::string> file_bytes_;  // file name -> serialized FileDescriptorProto
  std::vector<std::string> services_;
};

// The grpc.reflection.v1 and grpc.reflection.v1alpha services over `database`
// (which must outlive them); register both with the server.
std::unique_ptr<grpc::Service> NewReflectionV1Service(const ReflectionDatabase* database);
std::unique_ptr<grpc::Service> NewReflectionV1AlphaService(const ReflectionDatabase* database);

}  // namespace swingplate::service
