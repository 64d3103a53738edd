// Scenario runs without streamed samples: the summary of a resolved scenario,
// stoppable from another thread, as an API message carrying its label. Shared
// by Evaluate, sweeps and jobs.
//
// Thread safety: reentrant functions (each run owns its solver state).
#pragma once

#include <atomic>
#include <string_view>

#include "solver/scenario.h"
#include "solver/simulation.h"
#include "swingplate/v1/scenario.pb.h"

namespace swingplate::service {

// The summary message of `scenario`'s run; a run stopped by `stop` has
// RUN_STATUS_CANCELLED. A solver error (nothing ran) becomes RUN_STATUS_INVALID
// with the error's message.
v1::Summary RunToSummary(const Scenario& scenario, std::string_view label,
                         const std::atomic<bool>* stop, SampleSink* sink = nullptr);

}  // namespace swingplate::service
