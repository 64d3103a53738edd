#include <iostream>

#include "grpc/health/v1/health.grpc.pb.h"
#include "info_command.h"
#include "rpc_error.h"

namespace swingplate::cli {

CliStatus HealthCommand(const ConnectionOptions& connection, const HealthOptions& options) {
  auto channel = CreateChannel(connection);
  if (!channel.ok()) return channel.error();
  auto stub = grpc::health::v1::Health::NewStub(*channel);
  grpc::ClientContext context;
  ApplyDeadline(&context, connection, kDefaultHealthDeadlineS);
  context.set_wait_for_ready(options.wait);
  grpc::health::v1::HealthCheckRequest request;
  request.set_service(options.service);
  grpc::health::v1::HealthCheckResponse response;
  if (auto status = stub->Check(&context, request, &response); !status.ok()) {
    return RpcError(status, "health check", connection.target);
  }
  const std::string name =
      grpc::health::v1::HealthCheckResponse::ServingStatus_Name(response.status());
  if (!options.quiet) std::cout << name << "\n";
  if (response.status() != grpc::health::v1::HealthCheckResponse::SERVING) {
    return CliError{ExitCode::kFailure, "the server at '" + connection.target + "' is " + name};
  }
  return Success();
}

}  // namespace swingplate::cli
