// MessageRules (internal to server/convert): the checks that only make sense
// on the API message, before it is resolved into solver structs, and the
// translation of a solver validation error back to the field the user typed.
//
// Thread safety: stateless functions.
#pragma once

#include "status/problem_list.h"
#include "status/status.h"
#include "swingplate/v1/scenario.pb.h"

namespace swingplate::convert {

// Every set number finite and within its ParameterSpecs range; viscosity and
// damping factor not both set at one level; enum values known; a final time
// given with STOP_FINAL_TIME. Every problem is added to `problems`.
void CheckMessageRules(const v1::Scenario& message, ProblemList* problems);

// The solver validates resolved values and names resolved fields (e.g.
// "model.link2.stiffness_n_per_m"). When the user did not set that field but a
// field it was derived from (model.stiffness_n_per_m, model.delta_l_m,
// model.damping_factor, ...), the error is re-addressed to that field; the rule
// then says which resolved value was checked. Each problem of a multi-problem
// status is re-addressed on its own.
Status AttributeSolverError(const v1::Scenario& message, const Status& solver_error);

}  // namespace swingplate::convert
