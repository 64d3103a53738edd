#include "info_command.h"

#include <cstdio>
#include <iostream>

#include "number_format.h"
#include "rpc_error.h"
#include "scenario_input.h"
#include "swingplate/v1/service.grpc.pb.h"

namespace swingplate::cli {

CliResult<v1::ModelInfo> FetchModelInfo(const ConnectionOptions& connection) {
  auto channel = CreateChannel(connection);
  if (!channel.ok()) return channel.error();
  auto stub = v1::SimulationService::NewStub(*channel);
  grpc::ClientContext context;
  ApplyDeadline(&context, connection, kDefaultUnaryDeadlineS);
  v1::ModelInfo info;
  if (auto status = stub->GetModelInfo(&context, v1::GetModelInfoRequest(), &info); !status.ok()) {
    return RpcError(status, "GetModelInfo", connection.target);
  }
  return info;
}

CliResult<std::map<std::string, std::string>> ParameterUnits(const ConnectionOptions& connection) {
  auto info = FetchModelInfo(connection);
  if (!info.ok()) return info.error();
  std::map<std::string, std::string> units;
  for (const auto& p : info->parameters()) units[p.field()] = p.unit();
  return units;
}

CliStatus InfoCommand(const ConnectionOptions& connection, bool json) {
  auto fetched = FetchModelInfo(connection);
  if (!fetched.ok()) return fetched.error();
  const v1::ModelInfo& info = *fetched;
  if (json) {
    std::cout << ToJson(info, true) << "\n";
    return Success();
  }
  std::printf("swingplate server %s at %s\n\npresets\n", info.version().c_str(),
              connection.target.c_str());
  for (const auto& p : info.presets())
    std::printf("  %-20s %s\n", p.name().c_str(), p.description().c_str());
  std::printf("\nparameters (defaults under as_printed)\n  %-40s %-10s %14s  %-28s %s\n", "field",
              "unit", "default", "range", "description");
  for (const auto& p : info.parameters()) {
    const std::string range = std::string(p.min_exclusive() ? "(" : "[") + FormatDouble(p.min()) +
                              ", " + FormatDouble(p.max()) + "]";
    std::printf("  %-40s %-10s %14.6g  %-28s %s\n", p.field().c_str(), p.unit().c_str(),
                p.default_value(), range.c_str(), p.description().c_str());
  }
  std::printf("\naliases\n");
  for (const auto& a : info.aliases())
    std::printf("  %-12s %s\n", a.alias().c_str(), a.field().c_str());
  std::printf("\nchannels\n");
  for (const auto& c : info.channels()) {
    std::printf("  %-20s %-8s %s\n", c.name().c_str(), c.unit().c_str(), c.description().c_str());
  }
  const auto& l = info.limits();
  std::printf(
      "\nlimits\n  max_samples_per_call        %llu\n  max_simulated_time_s        %g\n"
      "  max_sweep_points            %llu\n  max_concurrent_jobs         %u\n"
      "  max_message_bytes           %llu\n  max_scenarios_per_evaluate  %u\n",
      static_cast<unsigned long long>(l.max_samples_per_call()), l.max_simulated_time_s(),
      static_cast<unsigned long long>(l.max_sweep_points()), l.max_concurrent_jobs(),
      static_cast<unsigned long long>(l.max_message_bytes()), l.max_scenarios_per_evaluate());
  return Success();
}

}  // namespace swingplate::cli
