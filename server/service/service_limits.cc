#include "service/service_limits.h"

#include <algorithm>
#include <string>

#include "service/rpc_errors.h"
#include "solver/work_bound.h"

namespace swingplate::service {

v1::Limits ServiceLimits::ToMessage() const {
  v1::Limits m;
  m.set_max_samples_per_call(max_samples_per_call);
  m.set_max_simulated_time_s(max_simulated_time_s);
  m.set_max_sweep_points(max_sweep_points);
  m.set_max_concurrent_jobs(max_concurrent_jobs);
  m.set_max_message_bytes(max_message_bytes);
  m.set_max_scenarios_per_evaluate(max_scenarios_per_evaluate);
  m.set_max_job_bytes(max_job_bytes);
  m.set_max_stored_job_bytes(max_stored_job_bytes);
  m.set_max_job_wall_s(max_job_wall_s);
  m.set_max_concurrent_streams(max_concurrent_streams);
  return m;
}

double SimulatedTimeBound(const Scenario& scenario) {
  return scenario.stop.kind == StopCondition::Kind::kFinalTime ? scenario.stop.final_time
                                                               : scenario.stop.max_time;
}

uint64_t StepCountBound(const Scenario& scenario) {
  if (scenario.solver.integrator == IntegratorKind::kRungeKutta4) {
    return WorstCaseWork(scenario).attempts;
  }
  return SaturatingCeil(SimulatedTimeBound(scenario) / scenario.solver.max_step);
}

grpc::Status ApplyRunLimits(Scenario* scenario, const ServiceLimits& limits,
                            std::string_view where) {
  const double time = SimulatedTimeBound(*scenario);
  if (time > limits.max_simulated_time_s) {
    return ResourceExhausted("max_simulated_time_s",
                             std::string(where) + " simulates up to " + FormatNumber(time) +
                                 " s, limit " + FormatNumber(limits.max_simulated_time_s) + " s");
  }
  const uint64_t steps = StepCountBound(*scenario);
  if (steps > limits.max_samples_per_call) {
    return ResourceExhausted("max_samples_per_call",
                             std::string(where) + " computes up to " + std::to_string(steps) +
                                 " steps, limit " + std::to_string(limits.max_samples_per_call));
  }
  if (scenario->solver.integrator != IntegratorKind::kRungeKutta4) {
    uint64_t& budget = scenario->solver.max_step_attempts;
    budget = std::min(budget, std::max<uint64_t>(1, limits.max_samples_per_call));
  }
  return grpc::Status::OK;
}

}  // namespace swingplate::service
