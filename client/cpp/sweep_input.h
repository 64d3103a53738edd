// Sweep input: builds a swingplate.v1.SweepSpec from a JSON sweep file and/or
// flags: a base scenario (scenario_input), axes written as
//   stiffness=5e7:6.5e8:25      linear spacing (start:stop:count, stop inclusive)
//   stiffness=log:5e7:6.5e8:25  geometric spacing (or --log-axis stiffness=5e7:6.5e8:25)
//   dl=-1e-4,0,1e-4             a list of values (a single value is a list of one)
// and --zip to pair the axes instead of the Cartesian product.
//
// Thread safety: pure functions.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "cli_result.h"
#include "scenario_input.h"
#include "swingplate/v1/service.pb.h"

namespace swingplate::cli {

struct SweepFlags {
  std::string sweep_file;  // JSON SweepSpec; empty = none
  ScenarioFlags base;      // merged into the spec's base scenario
  std::vector<std::string> axes;
  std::vector<std::string> log_axes;
  bool zip = false;
};

CliResult<v1::Axis> ParseAxis(std::string_view text, bool log_spacing);

CliResult<v1::SweepSpec> BuildSweepSpec(const SweepFlags& flags);

}  // namespace swingplate::cli
