#include "service/reflection_service.h"

#include <google/protobuf/descriptor.pb.h>

#include <type_traits>
#include <utility>

#include "grpc/reflection/v1/reflection.grpc.pb.h"
#include "grpc/reflection/v1alpha/reflection.grpc.pb.h"
#include "service/api_descriptor_set.h"
#include "service/call_guard.h"
#include "text/excerpt.h"

namespace swingplate::service {
namespace {

namespace rv1 = grpc::reflection::v1;
namespace rv1alpha = grpc::reflection::v1alpha;
using google::protobuf::FileDescriptor;

void SetError(grpc::StatusCode code, std::string message, rv1::ServerReflectionResponse* out) {
  rv1::ErrorResponse& error = *out->mutable_error_response();
  error.set_error_code(static_cast<int32_t>(code));
  error.set_error_message(std::move(message));
}

// Request -> v1 request and v1 response -> Response: the identity for v1; a
// trip through the wire format for v1alpha (same field numbers).
template <class From, class To>
void ConvertInto(const From& from, To* to) {
  if constexpr (std::is_same_v<From, To>) {
    *to = from;
  } else {
    to->ParseFromString(from.SerializeAsString());
  }
}

// One ServerReflectionInfo stream: read a request, write its answer, repeat
// until the client half-closes. gRPC serializes a reactor's callbacks and one
// read or write is outstanding at a time, so `sent_` needs no lock.
template <class Request, class Response>
class ReflectionReactor final : public grpc::ServerBidiReactor<Request, Response> {
 public:
  explicit ReflectionReactor(const ReflectionDatabase* database) : database_(database) {
    this->StartRead(&request_);
  }

  void OnReadDone(bool ok) override {
    if (!ok) {
      this->Finish(grpc::Status::OK);
      return;
    }
    grpc::Status status = Guard("ServerReflectionInfo", [this] {
      rv1::ServerReflectionRequest request;
      ConvertInto(request_, &request);
      rv1::ServerReflectionResponse response;
      database_->Answer(request, &sent_, &response);
      ConvertInto(response, &response_);
    });
    if (!status.ok()) return this->Finish(std::move(status));
    this->StartWrite(&response_);
  }

  void OnWriteDone(bool ok) override {
    if (!ok) {
      this->Finish(grpc::Status(grpc::StatusCode::CANCELLED, "the client went away"));
      return;
    }
    this->StartRead(&request_);
  }

  void OnDone() override { delete this; }

 private:
  const ReflectionDatabase* const database_;
  std::set<std::string> sent_;
  Request request_;
  Response response_;
};

template <class Base, class Request, class Response>
class ReflectionService final : public Base {
 public:
  explicit ReflectionService(const ReflectionDatabase* database) : database_(database) {}

  grpc::ServerBidiReactor<Request, Response>* ServerReflectionInfo(
      grpc::CallbackServerContext* /*context*/) override {
    return new ReflectionReactor<Request, Response>(database_);
  }

 private:
  const ReflectionDatabase* const database_;
};

}  // namespace

Result<std::unique_ptr<ReflectionDatabase>> ReflectionDatabase::Create(
    std::vector<std::string> services) {
  std::unique_ptr<ReflectionDatabase> db(new ReflectionDatabase());
  google::protobuf::FileDescriptorSet set;
  const std::string_view bytes = ApiDescriptorSet();
  if (!set.ParseFromArray(bytes.data(), static_cast<int>(bytes.size()))) {
    return Status::Internal("the embedded reflection descriptor set does not parse");
  }
  // protoc writes every file after its dependencies (--include_imports).
  for (const google::protobuf::FileDescriptorProto& file : set.file()) {
    if (db->pool_.BuildFile(file) == nullptr) {
      return Status::Internal("the embedded reflection descriptor set: cannot build " +
                              file.name());
    }
    db->file_bytes_[file.name()] = file.SerializeAsString();
  }
  for (const std::string& service : services) {
    if (db->pool_.FindServiceByName(service) == nullptr) {
      return Status::FailedPrecondition("reflection cannot describe the registered service " +
                                        service);
    }
  }
  db->services_ = std::move(services);
  return db;
}

const std::string* ReflectionDatabase::FileBytes(const std::string& file_name) const {
  auto it = file_bytes_.find(file_name);
  return it == file_bytes_.end() ? nullptr : &it->second;
}

void ReflectionDatabase::AddFileWithDependencies(const FileDescriptor* file,
                                                 std::set<std::string>* sent,
                                                 rv1::FileDescriptorResponse* out) const {
  // The requested file always (a client may have dropped it); each
  // dependency once per stream, as the protocol allows.
  out->add_file_descriptor_proto(*FileBytes(file->name()));
  sent->insert(file->name());
  std::vector<const FileDescriptor*> stack;
  for (int i = 0; i < file->dependency_count(); ++i) stack.push_back(file->dependency(i));
  while (!stack.empty()) {
    const FileDescriptor* dep = stack.back();
    stack.pop_back();
    if (!sent->insert(dep->name()).second) continue;
    out->add_file_descriptor_proto(*FileBytes(dep->name()));
    for (int i = 0; i < dep->dependency_count(); ++i) stack.push_back(dep->dependency(i));
  }
}

void ReflectionDatabase::AnswerWithFile(const FileDescriptor* file, const char* what,
                                        const std::string& name, std::set<std::string>* sent,
                                        rv1::ServerReflectionResponse* response) const {
  if (file == nullptr) {
    SetError(grpc::StatusCode::NOT_FOUND, std::string(what) + " not found: " + Excerpt(name),
             response);
  } else {
    AddFileWithDependencies(file, sent, response->mutable_file_descriptor_response());
  }
}

void ReflectionDatabase::Answer(const rv1::ServerReflectionRequest& request,
                                std::set<std::string>* sent,
                                rv1::ServerReflectionResponse* response) const {
  response->set_valid_host(request.host());
  *response->mutable_original_request() = request;
  using R = rv1::ServerReflectionRequest;
  switch (request.message_request_case()) {
    case R::kListServices:
      for (const std::string& name : services_) {
        response->mutable_list_services_response()->add_service()->set_name(name);
      }
      return;
    case R::kFileByFilename:
      AnswerWithFile(pool_.FindFileByName(request.file_by_filename()), "file",
                     request.file_by_filename(), sent, response);
      return;
    case R::kFileContainingSymbol:
      AnswerWithFile(pool_.FindFileContainingSymbol(request.file_containing_symbol()), "symbol",
                     request.file_containing_symbol(), sent, response);
      return;
    case R::kFileContainingExtension: {
      const rv1::ExtensionRequest& ext = request.file_containing_extension();
      const auto* type = pool_.FindMessageTypeByName(ext.containing_type());
      const auto* field =
          type == nullptr ? nullptr : pool_.FindExtensionByNumber(type, ext.extension_number());
      AnswerWithFile(field == nullptr ? nullptr : field->file(), "extension",
                     ext.containing_type() + " #" + std::to_string(ext.extension_number()), sent,
                     response);
      return;
    }
    case R::kAllExtensionNumbersOfType: {
      const auto* type = pool_.FindMessageTypeByName(request.all_extension_numbers_of_type());
      if (type == nullptr) {
        SetError(grpc::StatusCode::NOT_FOUND,
                 "type not found: " + Excerpt(request.all_extension_numbers_of_type()), response);
        return;
      }
      std::vector<const google::protobuf::FieldDescriptor*> extensions;
      pool_.FindAllExtensions(type, &extensions);
      rv1::ExtensionNumberResponse& out = *response->mutable_all_extension_numbers_response();
      out.set_base_type_name(type->full_name());
      for (const auto* e : extensions) out.add_extension_number(e->number());
      return;
    }
    case R::MESSAGE_REQUEST_NOT_SET:
      break;
  }
  SetError(grpc::StatusCode::UNIMPLEMENTED, "no message_request set", response);
}

std::unique_ptr<grpc::Service> NewReflectionV1Service(const ReflectionDatabase* database) {
  return std::make_unique<
      ReflectionService<rv1::ServerReflection::CallbackService, rv1::ServerReflectionRequest,
                        rv1::ServerReflectionResponse>>(database);
}

std::unique_ptr<grpc::Service> NewReflectionV1AlphaService(const ReflectionDatabase* database) {
  return std::make_unique<
      ReflectionService<rv1alpha::ServerReflection::CallbackService,
                        rv1alpha::ServerReflectionRequest, rv1alpha::ServerReflectionResponse>>(
      database);
}

}  // namespace swingplate::service
