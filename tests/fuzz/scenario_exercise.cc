#include "scenario_exercise.h"

#include <google/protobuf/util/message_differencer.h>

#include <algorithm>
#include <string>

#include "convert/scenario_conversion.h"
#include "fuzz_support.h"
#include "solver/simulation.h"
#include "solver/work_bound.h"

namespace swingplate::fuzz {
namespace {

using google::protobuf::util::MessageDifferencer;

// The resolved message is the scenario: resolving it again and writing it
// again must give the same message (scenario_conversion.h, ToMessage), and
// its JSON must parse back to it (the CLI and the clients exchange JSON).
void CheckRoundTrip(const Scenario& scenario) {
  const v1::Scenario full = convert::ToMessage(scenario);
  Result<Scenario> again = convert::ResolveScenario(full);
  FUZZ_CHECK(again.ok());
  FUZZ_CHECK(MessageDifferencer::Equals(convert::ToMessage(*again), full));
  Result<v1::Scenario> parsed = convert::ScenarioFromJson(convert::ToJson(full, false));
  FUZZ_CHECK(parsed.ok());
  FUZZ_CHECK(MessageDifferencer::Equals(*parsed, full));
}

// A run with the fuzz budget; what it did must not exceed WorstCaseWork.
void CheckShortRun(Scenario scenario) {
  scenario.solver.max_step_attempts =
      std::min<std::uint64_t>(scenario.solver.max_step_attempts, kMaxRunAttempts);
  scenario.solver.friction_max_iterations =
      std::min(scenario.solver.friction_max_iterations, kMaxFrictionIterations);
  FUZZ_CHECK(ValidateScenario(scenario).ok());
  const RunWork bound = WorstCaseWork(scenario);
  FUZZ_CHECK(bound.attempts <= kMaxRunAttempts);
  Result<Summary> summary = Simulate(scenario);
  if (!summary.ok()) return;  // e.g. no equilibrium: refused before running
  const SolverStatistics& stats = summary->stats;
  FUZZ_CHECK(stats.steps >= 0 && stats.rejected_steps >= 0);
  FUZZ_CHECK(static_cast<std::uint64_t>(stats.steps + stats.rejected_steps) <= bound.attempts);
  FUZZ_CHECK(static_cast<std::uint64_t>(stats.evaluations) <= bound.evaluations);
  FUZZ_CHECK(static_cast<std::uint64_t>(stats.friction_iterations) <= bound.friction_iterations);
  FUZZ_CHECK(!summary->message.empty() || summary->status == RunStatus::kOk);
}

}  // namespace

void ExerciseScenario(const v1::Scenario& message) {
  Result<Scenario> scenario = convert::ResolveScenario(message);
  if (!scenario.ok()) {
    // Refusals are InvalidArgument naming the field (scenario_conversion.h).
    FUZZ_CHECK(scenario.status().code() == StatusCode::kInvalidArgument);
    FUZZ_CHECK(!scenario.status().message().empty());
    return;
  }
  FUZZ_CHECK(ValidateScenario(*scenario).ok());
  CheckRoundTrip(*scenario);
  CheckShortRun(*scenario);
}

}  // namespace swingplate::fuzz
