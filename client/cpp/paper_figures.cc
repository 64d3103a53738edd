#include "paper_figures.h"

#include <algorithm>
#include <cctype>

#include "summary_columns.h"

namespace swingplate::cli {

v1::Scenario PaperScenario(const std::string& preset, double stiffness, double delta_l,
                           double delta_b, double damping, double friction_radius,
                           double friction_torque) {
  v1::Scenario s;
  s.set_preset(preset);
  auto* m = s.mutable_model();
  m->set_stiffness_n_per_m(stiffness);
  m->set_damping_factor(damping);
  m->set_friction_radius_m(friction_radius);
  m->set_friction_torque_nm(friction_torque);
  m->set_delta_l_m(delta_l);
  m->set_delta_b_m(delta_b);
  // paper_reproduction starts the springs Dl short by default (docs/model.md reading 3).
  return s;
}

v1::Scenario ToScenario(const paper::Case& c) {
  return PaperScenario(paper::PresetName(c.preset), c.stiffness, c.delta_l, c.delta_b, c.damping,
                       c.friction_radius, c.friction_torque);
}

paper::RunMeasures MeasuresOf(const v1::Summary& s) {
  static const v1::MemberForceAnalysis no_member;
  static const v1::ForceStatistics no_force;
  const v1::MemberForceAnalysis* found_member = FindMember(s, "N2");
  const v1::ForceStatistics* found_force = FindForce(s, "N2");
  const v1::MemberForceAnalysis& n2 = found_member ? *found_member : no_member;
  const v1::ForceStatistics& f2 = found_force ? *found_force : no_force;
  paper::RunMeasures m;
  // "ok", "friction_locking", ... as the local tool spells them.
  m.status = RunStatusName(s.status());
  std::transform(m.status.begin(), m.status.end(), m.status.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  m.tau_last_step_s = s.tau_last_step_s();
  m.phi1_tau_deg = s.phi1_tau_deg();
  m.delta_phi1_percent = s.delta_phi1_percent();
  m.max_phi1_dot_rad_s = s.max_phi1_dot_rad_s();
  m.n2_oscillation_end_phi1_deg = n2.oscillation_end_phi1_deg();
  m.n2_oscillation_end_time_s = n2.oscillation_end_time_s();
  m.n2_rise_start_n = n2.oscillation_end_value_n();
  m.n2_maximum_n = n2.maximum_n();
  m.n2_end_value_n = n2.end_value_n();
  m.n2_max_mean_n = n2.max_mean_n();
  m.n2_amplitude_at_max_mean_n = n2.amplitude_at_max_mean_n();
  m.n2_end_mean_n = n2.end_mean_n();
  m.n2_end_amplitude_n = n2.end_amplitude_n();
  m.n2_min_n = f2.min();
  m.n2_max_n = f2.max();
  m.n2_last_n = f2.end();
  return m;
}

}  // namespace swingplate::cli
