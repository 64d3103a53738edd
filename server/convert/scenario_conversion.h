// Conversion between the API messages (swingplate.v1, protobuf) and the
// solver's plain structs. This is the ONLY place that knows both; the solver
// never includes protobuf and the service never builds solver structs by hand.
//
// Resolution order for a Scenario message:
//   1. preset ("as_printed" default, "paper_reproduction") -> Parameters;
//   2. Model's uniform values (stiffness, viscosity or damping factor, r, M0, g);
//   3. per-link / per-hinge / plate overrides;
//   4. design variant: l2 += delta_l_m, b1 -= delta_b_m, b2 += delta_b_m;
//   5. damping factors -> viscosities with each link's own stiffness;
//   6. initial condition (equilibrium default; paper_reproduction starts the
//      springs delta_l short unless start_short_by_delta_l = false);
//   7. solver options and stop condition defaults;
//   8. validation (solver's ValidateScenario plus message-level rules such as
//      "viscosity_n_s_per_m and damping_factor are exclusive").
// Errors are InvalidArgument Status values naming the field path.
//
// Thread safety: stateless functions.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "solver/scenario.h"
#include "solver/simulation.h"
#include "solver/summary.h"
#include "status/status.h"
#include "swingplate/v1/scenario.pb.h"

namespace swingplate::convert {

// Message -> solver scenario (resolved and validated).
Result<Scenario> ResolveScenario(const v1::Scenario& message);

// Solver scenario -> a message with every field explicit; ResolveScenario of
// it gives the same Scenario.
v1::Scenario ToMessage(const Scenario& scenario, std::string_view label = {});

// The "resolved" scenario of a request (stream header, --print-resolved):
// ToMessage of its resolution, with the request's label and its provenance
// (what was asked for: preset, Dl, Db, D or beta as given; a request that
// already carries a provenance keeps it).
v1::Scenario ResolvedMessage(const v1::Scenario& requested, const Scenario& resolved);

v1::Summary ToMessage(const Summary& summary);
v1::InitialState ToMessage(const InitialState& initial);

// JSON (the proto3 JSON mapping; snake_case or lowerCamelCase; unknown fields
// rejected) <-> message.
Result<v1::Scenario> ScenarioFromJson(std::string_view json);
std::string ToJson(const google::protobuf::Message& message, bool pretty = true);

}  // namespace swingplate::convert
