// ExerciseScenario: what the server does with a client's Scenario message,
// for the scenario fuzz targets (JSON and binary): resolution and validation
// (convert/scenario_conversion.h), the resolved message's round trip through
// ResolveScenario and JSON, the cost bound (solver/work_bound.h) and a very
// short run whose work must stay within that bound.
//
// Thread safety: stateless; fuzz targets run single-threaded.
#pragma once

#include "swingplate/v1/scenario.pb.h"

namespace swingplate::fuzz {

// The most step attempts (and friction iterations per solve) the run of one
// fuzz input may take: keeps an execution in the millisecond range.
inline constexpr unsigned kMaxRunAttempts = 64;
inline constexpr int kMaxFrictionIterations = 50;

void ExerciseScenario(const v1::Scenario& message);

}  // namespace swingplate::fuzz
