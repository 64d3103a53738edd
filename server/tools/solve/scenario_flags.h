// ScenarioFlags: the scenario part of the swingplate-solve command line as
// plain values (main.cc parses them with CLI11), and how they build the
// Scenario message: the --scenario file first, then --preset and the named
// flags, then every --set path=value in the order given. Flags therefore
// override the file.
//
// Thread safety: plain values and a stateless function.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "status/status.h"
#include "swingplate/v1/scenario.pb.h"

namespace swingplate::solve {

struct ScenarioFlags {
  std::string scenario_file;  // empty: start from the empty (as_printed) scenario
  std::optional<std::string> preset;
  std::optional<std::string> label;
  // Aliases of convert/field_paths.h.
  std::optional<double> stiffness, damping, viscosity, dl, db, r, m0, phi1_deg, step;
  std::optional<std::string> method;      // fixed_point | newton
  std::optional<std::string> integrator;  // rk4 | dp45
  std::optional<std::string> stop;        // first_semicycle | semicycles:N | time:T
  std::vector<std::string> sets;          // path=value
};

// InvalidArgument naming the flag ("--stop") or the scenario field.
Result<v1::Scenario> BuildScenarioMessage(const ScenarioFlags& flags);

}  // namespace swingplate::solve
