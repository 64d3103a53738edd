// ToMessage(Summary) and ToMessage(InitialState): solver results -> API
// messages. Angles become the `_deg` fields; channel names come from the
// solver's channel table so that they match the history's column names.
#include <string>

#include "convert/angles.h"
#include "convert/scenario_conversion.h"

namespace swingplate::convert {
namespace {

v1::RunStatus RunStatusToMessage(RunStatus status) {
  switch (status) {
    case RunStatus::kOk:
      return v1::RUN_STATUS_OK;
    case RunStatus::kFrictionLocking:
      return v1::RUN_STATUS_FRICTION_LOCKING;
    case RunStatus::kNonConvergence:
      return v1::RUN_STATUS_NON_CONVERGENCE;
    case RunStatus::kInvalid:
      return v1::RUN_STATUS_INVALID;
    case RunStatus::kCancelled:
      return v1::RUN_STATUS_CANCELLED;
    case RunStatus::kTimeLimit:
      return v1::RUN_STATUS_TIME_LIMIT;
    case RunStatus::kStepLimit:
      return v1::RUN_STATUS_STEP_LIMIT;
  }
  return v1::RUN_STATUS_UNSPECIFIED;
}

std::string ChannelName(int channel) { return std::string(GetChannelInfo(channel).name); }

void Fill(const ForceStatistics& in, int channel, v1::ForceStatistics* out) {
  out->set_channel(ChannelName(channel));
  out->set_min(in.min);
  out->set_max(in.max);
  out->set_end(in.end);
  out->set_time_of_min_s(in.time_of_min);
  out->set_time_of_max_s(in.time_of_max);
}

void Fill(const MemberForceAnalysis& in, int channel, v1::MemberForceAnalysis* out) {
  out->set_channel(ChannelName(channel));
  out->set_has_smooth_rise(in.has_smooth_rise);
  out->set_oscillation_end_time_s(in.oscillation_end_time);
  out->set_oscillation_end_phi1_deg(RadiansToDegrees(in.oscillation_end_phi1));
  out->set_oscillation_end_value_n(in.oscillation_end_value);
  out->set_maximum_n(in.maximum);
  out->set_maximum_phi1_deg(RadiansToDegrees(in.maximum_phi1));
  out->set_end_value_n(in.end_value);
  out->set_max_mean_n(in.max_mean);
  out->set_amplitude_at_max_mean_n(in.amplitude_at_max_mean);
  out->set_end_mean_n(in.end_mean);
  out->set_end_amplitude_n(in.end_amplitude);
  out->set_local_extrema(static_cast<uint32_t>(in.local_extrema));
}

void Fill(const SolverStatistics& in, v1::SolverStatistics* out) {
  out->set_steps(static_cast<uint64_t>(in.steps));
  out->set_rejected_steps(static_cast<uint64_t>(in.rejected_steps));
  out->set_switch_steps(static_cast<uint64_t>(in.switch_steps));
  out->set_evaluations(static_cast<uint64_t>(in.evaluations));
  out->set_friction_iterations(static_cast<uint64_t>(in.friction_iterations));
  out->set_max_friction_iterations(static_cast<uint32_t>(in.max_friction_iterations));
  out->set_wall_seconds(in.wall_seconds);
  out->set_final_time_s(in.final_time);
  out->set_energy_balance_error_j(in.energy_balance_error);
}

}  // namespace

v1::InitialState ToMessage(const InitialState& initial) {
  v1::InitialState out;
  out.set_phi1_deg(RadiansToDegrees(initial.position[0]));
  out.set_l1_equilibrium_m(initial.equilibrium_position[1]);
  out.set_phi7_equilibrium_deg(RadiansToDegrees(initial.equilibrium_position[2]));
  out.set_holding_force_n(initial.holding_force);
  out.set_equilibrium_residual(initial.equilibrium_residual);
  out.set_l1_m(initial.position[1]);
  out.set_phi7_deg(RadiansToDegrees(initial.position[2]));
  out.set_phi1_dot_rad_s(initial.velocity[0]);
  out.set_l1_dot_m_s(initial.velocity[1]);
  out.set_phi7_dot_rad_s(initial.velocity[2]);
  out.set_iterations(static_cast<uint32_t>(initial.iterations));
  return out;
}

v1::Summary ToMessage(const Summary& summary) {
  v1::Summary out;
  out.set_status(RunStatusToMessage(summary.status));
  out.set_message(summary.message);
  out.set_failure_time_s(summary.failure_time);
  *out.mutable_initial() = ToMessage(summary.initial);
  out.set_semicycle_complete(summary.semicycle_complete);
  out.set_tau_s(summary.tau);
  out.set_tau_last_step_s(summary.tau_last_step);
  out.set_phi1_tau_deg(RadiansToDegrees(summary.phi1_tau));
  out.set_phi1_last_step_deg(RadiansToDegrees(summary.phi1_last_step));
  out.set_delta_phi1_percent(summary.delta_phi1);
  out.set_max_phi1_dot_rad_s(summary.max_phi1_dot);
  for (double t : summary.semicycle_end_times) out.add_semicycle_end_times_s(t);
  for (double phi : summary.semicycle_end_phi1)
    out.add_semicycle_end_phi1_deg(RadiansToDegrees(phi));
  for (int c = kForceChannelFirst; c <= kForceChannelLast; ++c)
    Fill(summary.force(c), c, out.add_forces());
  constexpr int kMemberChannels[3] = {kN2, kN4, kN6};
  for (size_t k = 0; k < 3; ++k) Fill(summary.members[k], kMemberChannels[k], out.add_members());
  Fill(summary.stats, out.mutable_stats());
  for (const SemicycleRecord& c : summary.semicycles) {
    v1::Semicycle& m = *out.add_semicycles();
    m.set_end_time_s(c.end_time);
    m.set_end_phi1_deg(RadiansToDegrees(c.end_phi1));
    m.set_friction_work_j(c.friction_work);
    m.set_damping_work_j(c.damping_work);
  }
  out.set_semicycle_count(static_cast<uint64_t>(summary.semicycle_count));
  const RestState& r = summary.rest;
  v1::Rest& rest = *out.mutable_rest();
  rest.set_at_rest(r.at_rest);
  rest.set_time_s(r.time);
  rest.set_phi1_deg(RadiansToDegrees(r.phi1));
  rest.set_driving_torque_nm(r.driving_torque);
  rest.set_static_capacity_nm(r.static_capacity);
  rest.set_holding_margin_nm(r.holding_margin);
  rest.set_absorbed_energy_j(r.absorbed_energy);
  return out;
}

}  // namespace swingplate::convert
