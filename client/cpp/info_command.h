// `swingplate info`: GetModelInfo as tables (parameters with units, defaults
// and ranges; presets; channels; aliases; limits) or JSON.
// `swingplate health`: grpc.health.v1 Check; exit 0 when SERVING, 1 when the
// server answers anything else (NOT_SERVING while draining), 4 when it cannot
// be reached: usable as a container probe.
//
// Thread safety: commands; call from main().
#pragma once

#include <map>
#include <string>

#include "channel_factory.h"
#include "cli_result.h"
#include "swingplate/v1/service.pb.h"

namespace swingplate::cli {

CliStatus InfoCommand(const ConnectionOptions& connection, bool json);

// The server's ModelInfo (GetModelInfo), and its parameters' units by field
// path (the units of sweep axes in CSV headers).
CliResult<v1::ModelInfo> FetchModelInfo(const ConnectionOptions& connection);
CliResult<std::map<std::string, std::string>> ParameterUnits(const ConnectionOptions& connection);

struct HealthOptions {
  std::string service;  // "" = the whole server
  bool wait = false;    // wait for the server to come up (within the deadline)
  bool quiet = false;
};
inline constexpr double kDefaultHealthDeadlineS = 5.0;

CliStatus HealthCommand(const ConnectionOptions& connection, const HealthOptions& options);

}  // namespace swingplate::cli
