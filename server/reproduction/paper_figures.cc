#include "reproduction/paper_figures.h"

#include <atomic>
#include <chrono>
#include <thread>

#include "solver/simulation.h"

namespace swingplate::reproduction {

Preset PresetAt(int index) { return index == 0 ? Preset::kPaperReproduction : Preset::kAsPrinted; }

Scenario PaperScenario(Preset preset, double c, double dl, double db, double damping, double r,
                       double m0) {
  Scenario s;
  s.parameters = PresetParameters(preset);
  for (LinkParameters& l : s.parameters.links) {
    l.stiffness = c;
    l.viscosity = ViscosityFromDampingFactor(damping, c, s.parameters.plate_mass);
  }
  for (HingeParameters& h : s.parameters.hinges) {
    h.friction_radius = r;
    h.friction_torque = m0;
  }
  ApplyDesignVariant(&s.parameters, dl, db);
  if (preset == Preset::kPaperReproduction) s.initial.l1_offset = -dl;  // docs/model.md reading 3
  return s;
}

Scenario ToScenario(const paper::Case& c) {
  return PaperScenario(PresetAt(c.preset), c.stiffness, c.delta_l, c.delta_b, c.damping,
                       c.friction_radius, c.friction_torque);
}

paper::RunMeasures MeasuresOf(const Summary& s) {
  constexpr double kDeg = 3.14159265358979323846 / 180.0;
  const MemberForceAnalysis& n2 = s.members[0];
  paper::RunMeasures m;
  m.status = std::string(RunStatusName(s.status));
  m.tau_last_step_s = s.tau_last_step;
  m.phi1_tau_deg = s.phi1_tau / kDeg;
  m.delta_phi1_percent = s.delta_phi1;
  m.max_phi1_dot_rad_s = s.max_phi1_dot;
  m.n2_oscillation_end_phi1_deg = n2.oscillation_end_phi1 / kDeg;
  m.n2_oscillation_end_time_s = n2.oscillation_end_time;
  m.n2_rise_start_n = n2.oscillation_end_value;
  m.n2_maximum_n = n2.maximum;
  m.n2_end_value_n = n2.end_value;
  m.n2_max_mean_n = n2.max_mean;
  m.n2_amplitude_at_max_mean_n = n2.amplitude_at_max_mean;
  m.n2_end_mean_n = n2.end_mean;
  m.n2_end_amplitude_n = n2.end_amplitude;
  m.n2_min_n = s.force(kN2).min;
  m.n2_max_n = s.force(kN2).max;
  m.n2_last_n = s.force(kN2).end;
  return m;
}

paper::Reproduction ComputeReproduction(int stiffness_points, int threads) {
  const auto start = std::chrono::steady_clock::now();
  const paper::ReproductionPlan plan(stiffness_points);
  const std::vector<paper::Case>& cases = plan.cases();
  std::vector<paper::RunMeasures> results(cases.size());
  std::atomic<size_t> next{0};
  const auto worker = [&] {
    for (size_t i = next++; i < cases.size(); i = next++) {
      Result<Summary> r = Simulate(ToScenario(cases[i]));
      if (r.ok()) {
        results[i] = MeasuresOf(*r);
      } else {
        results[i].status = "invalid";
      }
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  for (std::thread& t : pool) t.join();
  paper::Reproduction rep = plan.Evaluate(results);
  rep.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return rep;
}

}  // namespace swingplate::reproduction
