// grpc.health.v1 and server reflection (v1 and v1alpha) as tools use them:
// every listed service resolves, both protocol versions answer the same bytes,
// the descriptors equal the generated code's and carry the proto comments;
// per-service health names follow the server's state, Watch reports changes,
// and an open Watch does not hold up a shutdown.
#include <google/protobuf/descriptor.pb.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <thread>

#include "grpc/health/v1/health.grpc.pb.h"
#include "grpc/reflection/v1/reflection.grpc.pb.h"
#include "grpc/reflection/v1alpha/reflection.grpc.pb.h"
#include "service/health_service.h"
#include "service_test_support.h"

namespace swingplate::testing {
namespace {

namespace rv1 = grpc::reflection::v1;
namespace rv1alpha = grpc::reflection::v1alpha;
using grpc::health::v1::HealthCheckRequest;
using grpc::health::v1::HealthCheckResponse;

// Sends `requests` on one reflection stream (any version), returns the answers.
template <class Service, class Request, class Response>
std::vector<Response> Reflect(const std::shared_ptr<grpc::Channel>& channel,
                              const std::vector<Request>& requests) {
  auto stub = Service::NewStub(channel);
  grpc::ClientContext context;
  auto stream = stub->ServerReflectionInfo(&context);
  std::vector<Response> answers;
  for (const Request& r : requests) {
    EXPECT_TRUE(stream->Write(r));
    Response response;
    EXPECT_TRUE(stream->Read(&response));
    answers.push_back(response);
  }
  stream->WritesDone();
  const grpc::Status status = stream->Finish();
  EXPECT_TRUE(status.ok()) << status.error_message();
  return answers;
}

std::vector<rv1::ServerReflectionResponse> ReflectV1(
    const std::shared_ptr<grpc::Channel>& channel,
    const std::vector<rv1::ServerReflectionRequest>& requests) {
  return Reflect<rv1::ServerReflection, rv1::ServerReflectionRequest,
                 rv1::ServerReflectionResponse>(channel, requests);
}

rv1::ServerReflectionRequest ListServices() {
  rv1::ServerReflectionRequest r;
  r.set_list_services("*");
  return r;
}

rv1::ServerReflectionRequest Symbol(const std::string& name) {
  rv1::ServerReflectionRequest r;
  r.set_file_containing_symbol(name);
  return r;
}

std::vector<std::string> Names(const rv1::ServerReflectionResponse& response) {
  std::vector<std::string> names;
  for (const auto& s : response.list_services_response().service()) names.push_back(s.name());
  return names;
}

google::protobuf::FileDescriptorProto FileNamed(const rv1::FileDescriptorResponse& files,
                                                const std::string& name) {
  for (const std::string& bytes : files.file_descriptor_proto()) {
    google::protobuf::FileDescriptorProto file;
    EXPECT_TRUE(file.ParseFromString(bytes));
    if (file.name() == name) return file;
  }
  ADD_FAILURE() << name << " not sent";
  return {};
}

TEST(ReflectionTest, EveryListedServiceResolvesInBothVersions) {
  InProcessServer server;
  auto answers = ReflectV1(server.stubs().channel, {ListServices()});
  std::vector<std::string> services = Names(answers[0]);
  std::sort(services.begin(), services.end());
  EXPECT_EQ(services, (std::vector<std::string>{
                          "grpc.health.v1.Health", "grpc.reflection.v1.ServerReflection",
                          "grpc.reflection.v1alpha.ServerReflection", "swingplate.v1.JobService",
                          "swingplate.v1.SimulationService"}));
  std::vector<rv1::ServerReflectionRequest> requests = {ListServices()};
  for (const std::string& name : services) requests.push_back(Symbol(name));
  // The same stream, then the same requests over v1alpha: identical bytes.
  auto v1 = ReflectV1(server.stubs().channel, requests);
  std::vector<rv1alpha::ServerReflectionRequest> alpha_requests(requests.size());
  for (size_t i = 0; i < requests.size(); ++i) {
    ASSERT_TRUE(alpha_requests[i].ParseFromString(requests[i].SerializeAsString()));
  }
  auto alpha = Reflect<rv1alpha::ServerReflection, rv1alpha::ServerReflectionRequest,
                       rv1alpha::ServerReflectionResponse>(server.stubs().channel, alpha_requests);
  ASSERT_EQ(v1.size(), alpha.size());
  for (size_t i = 0; i < v1.size(); ++i) {
    EXPECT_EQ(v1[i].SerializeAsString(), alpha[i].SerializeAsString()) << i;
    if (i == 0) continue;
    EXPECT_FALSE(v1[i].has_error_response())
        << services[i - 1] << ": " << v1[i].error_response().error_message();
    EXPECT_GT(v1[i].file_descriptor_response().file_descriptor_proto_size(), 0);
  }
  // Health is described: a tool can call Check with no schema of its own.
  auto health = ReflectV1(server.stubs().channel, {Symbol("grpc.health.v1.Health.Check")});
  auto file = FileNamed(health[0].file_descriptor_response(), "grpc/health/v1/health.proto");
  EXPECT_EQ(file.service(0).method(0).name(), "Check");
}

TEST(ReflectionTest, DescriptorsEqualTheGeneratedCodeAndCarryTheComments) {
  InProcessServer server;
  auto answers =
      ReflectV1(server.stubs().channel, {Symbol("swingplate.v1.Model.stiffness_n_per_m")});
  const auto& files = answers[0].file_descriptor_response();
  // scenario.proto, and nothing else: it imports nothing.
  ASSERT_EQ(files.file_descriptor_proto_size(), 1);
  google::protobuf::FileDescriptorProto served = FileNamed(files, "swingplate/v1/scenario.proto");
  ASSERT_TRUE(served.has_source_code_info());
  bool documented = false;
  for (const auto& location : served.source_code_info().location()) {
    if (location.trailing_comments().find("c, default 5e8") != std::string::npos) documented = true;
  }
  EXPECT_TRUE(documented) << "the comment on Model.stiffness_n_per_m is not in the descriptor";
  served.clear_source_code_info();
  google::protobuf::FileDescriptorProto generated;
  v1::Scenario::descriptor()->file()->CopyTo(&generated);
  v1::Scenario::descriptor()->file()->CopyJsonNameTo(&generated);  // protoc's sets carry json_name
  EXPECT_EQ(served.DebugString(), generated.DebugString());

  // service.proto with its dependency, which this stream has already sent: only once.
  auto more = ReflectV1(server.stubs().channel, {Symbol("swingplate.v1.SimulationService.Simulate"),
                                                 Symbol("swingplate.v1.Summary")});
  std::vector<std::string> first;
  for (const std::string& bytes : more[0].file_descriptor_response().file_descriptor_proto()) {
    google::protobuf::FileDescriptorProto f;
    ASSERT_TRUE(f.ParseFromString(bytes));
    first.push_back(f.name());
    const auto* compiled =
        google::protobuf::DescriptorPool::generated_pool()->FindFileByName(f.name());
    ASSERT_NE(compiled, nullptr) << f.name();
    google::protobuf::FileDescriptorProto expected;
    compiled->CopyTo(&expected);
    compiled->CopyJsonNameTo(&expected);
    f.clear_source_code_info();
    EXPECT_EQ(f.DebugString(), expected.DebugString()) << f.name();
  }
  std::sort(first.begin(), first.end());
  EXPECT_EQ(first, (std::vector<std::string>{"swingplate/v1/scenario.proto",
                                             "swingplate/v1/service.proto"}));
  ASSERT_EQ(more[1].file_descriptor_response().file_descriptor_proto_size(), 1);
}

TEST(ReflectionTest, UnknownNamesAreNotFound) {
  InProcessServer server;
  rv1::ServerReflectionRequest by_file;
  by_file.set_file_by_filename(std::string(1000, 'x'));
  auto answers = ReflectV1(server.stubs().channel, {Symbol("no.such.Symbol"), by_file});
  for (const auto& a : answers) {
    ASSERT_TRUE(a.has_error_response());
    EXPECT_EQ(a.error_response().error_code(), grpc::StatusCode::NOT_FOUND);
    EXPECT_LT(a.error_response().error_message().size(), 120u);  // client text as an excerpt
  }
}

HealthCheckResponse::ServingStatus Check(const std::shared_ptr<grpc::Channel>& channel,
                                         const std::string& service,
                                         grpc::StatusCode* code = nullptr) {
  auto stub = grpc::health::v1::Health::NewStub(channel);
  grpc::ClientContext context;
  HealthCheckRequest request;
  request.set_service(service);
  HealthCheckResponse response;
  const grpc::Status status = stub->Check(&context, request, &response);
  if (code != nullptr) *code = status.error_code();
  return response.status();
}

TEST(HealthTest, PerServiceNamesAndUnknownNames) {
  InProcessServer server;
  auto channel = server.stubs().channel;
  for (const char* name : {"", "swingplate.v1.SimulationService", "swingplate.v1.JobService"}) {
    grpc::StatusCode code;
    EXPECT_EQ(Check(channel, name, &code), HealthCheckResponse::SERVING) << name;
    EXPECT_EQ(code, grpc::StatusCode::OK);
  }
  grpc::StatusCode code;
  Check(channel, "swingplate.v1.NoSuchService", &code);
  EXPECT_EQ(code, grpc::StatusCode::NOT_FOUND);

  // The API a component uses when its service cannot work (the job store down).
  server.server().health().SetServing(service::kJobServiceName, false);
  EXPECT_EQ(Check(channel, "swingplate.v1.JobService"), HealthCheckResponse::NOT_SERVING);
  EXPECT_EQ(Check(channel, "swingplate.v1.SimulationService"), HealthCheckResponse::SERVING);
  EXPECT_EQ(Check(channel, ""), HealthCheckResponse::SERVING);
  server.server().health().SetServing(service::kJobServiceName, true);
  EXPECT_EQ(Check(channel, "swingplate.v1.JobService"), HealthCheckResponse::SERVING);
}

TEST(HealthTest, WatchReportsChangesAndEndsAtShutdownWithoutWaitingForGrace) {
  InProcessServer server;
  auto stub = grpc::health::v1::Health::NewStub(server.stubs().channel);
  grpc::ClientContext context;
  HealthCheckRequest request;
  request.set_service("swingplate.v1.JobService");
  auto reader = stub->Watch(&context, request);
  HealthCheckResponse response;
  ASSERT_TRUE(reader->Read(&response));
  EXPECT_EQ(response.status(), HealthCheckResponse::SERVING);
  server.server().health().SetServing(service::kJobServiceName, false);
  ASSERT_TRUE(reader->Read(&response));
  EXPECT_EQ(response.status(), HealthCheckResponse::NOT_SERVING);
  server.server().health().SetServing(service::kJobServiceName, true);
  ASSERT_TRUE(reader->Read(&response));
  EXPECT_EQ(response.status(), HealthCheckResponse::SERVING);

  // A watch of a name nobody registered stays open with SERVICE_UNKNOWN.
  grpc::ClientContext unknown_context;
  request.set_service("later.Service");
  auto unknown = stub->Watch(&unknown_context, request);
  ASSERT_TRUE(unknown->Read(&response));
  EXPECT_EQ(response.status(), HealthCheckResponse::SERVICE_UNKNOWN);

  const auto start = std::chrono::steady_clock::now();
  std::thread shutdown([&] { server.server().Shutdown(std::chrono::seconds(30)); });
  ASSERT_TRUE(reader->Read(&response));
  EXPECT_EQ(response.status(), HealthCheckResponse::NOT_SERVING);
  EXPECT_FALSE(reader->Read(&response));
  EXPECT_EQ(reader->Finish().error_code(), grpc::StatusCode::UNAVAILABLE);
  EXPECT_FALSE(unknown->Read(&response));
  EXPECT_EQ(unknown->Finish().error_code(), grpc::StatusCode::UNAVAILABLE);
  shutdown.join();
  // Not a timing assertion on speed: the bound is the 30 s grace it must not wait for.
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(20));
}

}  // namespace
}  // namespace swingplate::testing
