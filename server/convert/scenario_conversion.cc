// ResolveScenario and ToMessage(Scenario): the resolution order of
// scenario_conversion.h, steps 1-8. (Summaries: summary_conversion.cc; JSON:
// json_conversion.cc.)
#include "convert/scenario_conversion.h"

#include <array>

#include "convert/angles.h"
#include "convert/message_rules.h"
#include "status/problem_list.h"

namespace swingplate::convert {
namespace {

constexpr double kDefaultPhi1Degrees = -30.0;  // scenario.proto: Equilibrium/ExplicitState.phi1_deg

// How a member's dashpot is given until step 5 turns it into beta_k: either a
// viscosity, or a damping factor converted with the member's final stiffness.
struct DampingInput {
  bool is_viscosity = false;
  double value = 0.0;
};

std::array<const v1::Link*, 3> Links(const v1::Model& m) {
  return {&m.link1(), &m.link2(), &m.link3()};
}
std::array<const v1::Hinge*, 6> Hinges(const v1::Model& m) {
  return {&m.hinge1(), &m.hinge2(), &m.hinge3(), &m.hinge4(), &m.hinge5(), &m.hinge6()};
}
std::array<v1::Link*, 3> MutableLinks(v1::Model* m) {
  return {m->mutable_link1(), m->mutable_link2(), m->mutable_link3()};
}
std::array<v1::Hinge*, 6> MutableHinges(v1::Model* m) {
  return {m->mutable_hinge1(), m->mutable_hinge2(), m->mutable_hinge3(),
          m->mutable_hinge4(), m->mutable_hinge5(), m->mutable_hinge6()};
}

// Steps 2-5.
Parameters ResolveParameters(const v1::Model& m, Preset preset) {
  Parameters p = PresetParameters(preset);  // step 1
  // The preset's dashpots are stated as D (0.1, solver/parameters.h): keep them
  // as damping factors so that a changed stiffness or plate mass changes beta.
  std::array<DampingInput, 3> damping;
  for (size_t k = 0; k < 3; ++k) {
    const LinkParameters& l = p.links[k];
    damping[k] = {false, DampingFactorFromViscosity(l.viscosity, l.stiffness, p.plate_mass)};
  }

  // 2. uniform values.
  for (size_t k = 0; k < 3; ++k) {
    if (m.has_stiffness_n_per_m()) p.links[k].stiffness = m.stiffness_n_per_m();
    if (m.has_viscosity_n_s_per_m()) damping[k] = {true, m.viscosity_n_s_per_m()};
    if (m.has_damping_factor()) damping[k] = {false, m.damping_factor()};
  }
  for (HingeParameters& h : p.hinges) {
    if (m.has_friction_radius_m()) h.friction_radius = m.friction_radius_m();
    if (m.has_friction_torque_nm()) h.friction_torque = m.friction_torque_nm();
  }
  if (m.has_gravity_m_s2()) p.gravity = m.gravity_m_s2();

  // 3. overrides.
  const v1::Plate& plate = m.plate();
  if (plate.has_mass_kg()) p.plate_mass = plate.mass_kg();
  if (plate.has_inertia_kg_m2()) p.plate_inertia = plate.inertia_kg_m2();
  if (plate.has_b1_m()) p.b1 = plate.b1_m();
  if (plate.has_b2_m()) p.b2 = plate.b2_m();
  if (plate.has_b3_m()) p.b3 = plate.b3_m();
  if (plate.has_b4_m()) p.b4 = plate.b4_m();
  const auto links = Links(m);
  for (size_t k = 0; k < 3; ++k) {
    const v1::Link& in = *links[k];
    LinkParameters& l = p.links[k];
    if (in.has_mass_kg()) l.mass = in.mass_kg();
    if (in.has_inertia_kg_m2()) l.inertia = in.inertia_kg_m2();
    if (in.has_length_m()) l.length = in.length_m();
    if (in.has_com_distance_m()) l.com_distance = in.com_distance_m();
    if (in.has_stiffness_n_per_m()) l.stiffness = in.stiffness_n_per_m();
    if (in.has_viscosity_n_s_per_m()) damping[k] = {true, in.viscosity_n_s_per_m()};
    if (in.has_damping_factor()) damping[k] = {false, in.damping_factor()};
  }
  const auto hinges = Hinges(m);
  for (size_t j = 0; j < 6; ++j) {
    if (hinges[j]->has_friction_radius_m())
      p.hinges[j].friction_radius = hinges[j]->friction_radius_m();
    if (hinges[j]->has_friction_torque_nm())
      p.hinges[j].friction_torque = hinges[j]->friction_torque_nm();
  }

  const v1::FrictionLaw& law = m.friction_law();
  FrictionLawParameters& f = p.friction_law;
  f.kind = law.kind() == v1::FRICTION_LAW_REGULARISED  ? FrictionLawKind::kRegularised
           : law.kind() == v1::FRICTION_LAW_STICK_SLIP ? FrictionLawKind::kStickSlip
                                                       : FrictionLawKind::kKineticCoulomb;
  if (law.has_static_ratio()) f.static_ratio = law.static_ratio();
  if (law.has_stiction_velocity_rad_s()) {
    f.stiction_velocity = law.stiction_velocity_rad_s();
    f.transition_velocity = 1.5 * f.stiction_velocity;  // Adams' default ratio
  }
  if (law.has_transition_velocity_rad_s()) f.transition_velocity = law.transition_velocity_rad_s();

  // 4. design variant.
  ApplyDesignVariant(&p, m.delta_l_m(), m.delta_b_m());

  // 5. damping factors -> viscosities with each member's own stiffness.
  for (size_t k = 0; k < 3; ++k) {
    p.links[k].viscosity =
        damping[k].is_viscosity
            ? damping[k].value
            : ViscosityFromDampingFactor(damping[k].value, p.links[k].stiffness, p.plate_mass);
  }
  return p;
}

// Step 6.
InitialCondition ResolveInitial(const v1::Scenario& message, const Parameters& p, Preset preset) {
  InitialCondition ic;
  const v1::InitialCondition& in = message.initial();
  if (in.has_explicit_state()) {
    const v1::ExplicitState& e = in.explicit_state();
    ic.kind = InitialCondition::Kind::kExplicit;
    ic.position =
        Vector3(DegreesToRadians(e.has_phi1_deg() ? e.phi1_deg() : kDefaultPhi1Degrees),
                e.has_l1_m() ? e.l1_m() : p.links[0].length, DegreesToRadians(e.phi7_deg()));
    ic.velocity = Vector3(e.phi1_dot_rad_s(), e.l1_dot_m_s(), e.phi7_dot_rad_s());
    return ic;
  }
  const v1::Equilibrium& e = in.equilibrium();  // the default instance when unset
  ic.kind = InitialCondition::Kind::kEquilibrium;
  ic.phi1_0 = DegreesToRadians(e.has_phi1_deg() ? e.phi1_deg() : kDefaultPhi1Degrees);
  ic.l1_offset = e.l1_offset_m();
  ic.phi7_offset = DegreesToRadians(e.phi7_offset_deg());
  // docs/model.md reading 3: under paper_reproduction the springs start Dl short.
  const bool start_short = e.has_start_short_by_delta_l() ? e.start_short_by_delta_l()
                                                          : preset == Preset::kPaperReproduction;
  if (start_short) ic.l1_offset -= message.model().delta_l_m();
  ic.velocity = Vector3(e.phi1_dot_rad_s(), e.l1_dot_m_s(), e.phi7_dot_rad_s());
  return ic;
}

// Step 7.
SolverOptions ResolveSolver(const v1::SolverOptions& in) {
  SolverOptions o;
  o.friction_method = in.friction_method() == v1::FRICTION_METHOD_NEWTON
                          ? FrictionMethod::kNewton
                          : FrictionMethod::kFixedPoint;
  o.formulation = in.formulation() == v1::FORMULATION_NEWTON_EULER
                      ? DynamicsFormulation::kNewtonEuler
                      : DynamicsFormulation::kLagrange;
  o.integrator = in.integrator() == v1::INTEGRATOR_DORMAND_PRINCE_45
                     ? IntegratorKind::kDormandPrince45
                     : IntegratorKind::kRungeKutta4;
  if (in.has_friction_tolerance_nm()) o.friction_tolerance = in.friction_tolerance_nm();
  // Range-checked (1..10000) by CheckMessageRules before this cast.
  if (in.has_friction_max_iterations())
    o.friction_max_iterations = static_cast<int>(in.friction_max_iterations());
  if (in.has_step_s()) o.step = in.step_s();
  if (in.has_relative_tolerance()) o.relative_tolerance = in.relative_tolerance();
  if (in.has_absolute_tolerance()) o.absolute_tolerance = in.absolute_tolerance();
  if (in.has_max_step_s()) o.max_step = in.max_step_s();
  if (in.has_min_step_s()) o.min_step = in.min_step_s();
  if (in.has_max_step_attempts()) o.max_step_attempts = in.max_step_attempts();
  return o;
}

StopCondition ResolveStop(const v1::StopCondition& in) {
  StopCondition s;
  switch (in.kind()) {
    case v1::STOP_SEMICYCLES:
      s.kind = StopCondition::Kind::kSemicycles;
      break;
    case v1::STOP_FINAL_TIME:
      s.kind = StopCondition::Kind::kFinalTime;
      break;
    case v1::STOP_AT_REST:
      s.kind = StopCondition::Kind::kAtRest;
      break;
    default:
      s.kind = StopCondition::Kind::kFirstSemicycle;
      break;
  }
  if (in.has_semicycles())
    s.semicycles = static_cast<int>(in.semicycles());  // range-checked (1..1000)
  if (in.has_final_time_s()) s.final_time = in.final_time_s();
  if (in.has_max_time_s()) s.max_time = in.max_time_s();
  return s;
}

}  // namespace

Result<Scenario> ResolveScenario(const v1::Scenario& message) {
  // Steps 1 and 8a: every problem the message itself shows, all reported;
  // the resolved values are checked only for a message without any.
  ProblemList problems;
  Result<Preset> preset = ParsePreset(message.preset());
  if (!preset.ok()) problems.Add("preset", preset.status().rule());
  CheckMessageRules(message, &problems);
  if (!problems.empty()) return problems.ToStatus();

  Scenario scenario;
  scenario.parameters = ResolveParameters(message.model(), *preset);
  scenario.initial = ResolveInitial(message, scenario.parameters, *preset);
  scenario.solver = ResolveSolver(message.solver());
  scenario.stop = ResolveStop(message.stop());

  if (Status s = ValidateScenario(scenario); !s.ok()) return AttributeSolverError(message, s);
  return scenario;
}

v1::Scenario ToMessage(const Scenario& scenario, std::string_view label) {
  v1::Scenario out;
  // Every value below is explicit, so the preset only names the defaults'
  // origin; start_short_by_delta_l = false keeps it from shifting L1 again.
  out.set_preset(std::string(PresetName(Preset::kAsPrinted)));
  out.set_label(std::string(label));

  const Parameters& p = scenario.parameters;
  v1::Model& m = *out.mutable_model();
  m.set_delta_l_m(0.0);
  m.set_delta_b_m(0.0);
  m.set_gravity_m_s2(p.gravity);
  // The uniform values are stated only when every member / hinge agrees (they
  // are then what a reader expects to find there); per-member values follow.
  const auto& l = p.links;
  if (l[0].stiffness == l[1].stiffness && l[1].stiffness == l[2].stiffness)
    m.set_stiffness_n_per_m(l[0].stiffness);
  if (l[0].viscosity == l[1].viscosity && l[1].viscosity == l[2].viscosity)
    m.set_viscosity_n_s_per_m(l[0].viscosity);
  bool same_radius = true, same_torque = true;
  for (const HingeParameters& h : p.hinges) {
    same_radius = same_radius && h.friction_radius == p.hinges[0].friction_radius;
    same_torque = same_torque && h.friction_torque == p.hinges[0].friction_torque;
  }
  if (same_radius) m.set_friction_radius_m(p.hinges[0].friction_radius);
  if (same_torque) m.set_friction_torque_nm(p.hinges[0].friction_torque);

  v1::Plate& plate = *m.mutable_plate();
  plate.set_mass_kg(p.plate_mass);
  plate.set_inertia_kg_m2(p.plate_inertia);
  plate.set_b1_m(p.b1);
  plate.set_b2_m(p.b2);
  plate.set_b3_m(p.b3);
  plate.set_b4_m(p.b4);
  const auto links = MutableLinks(&m);
  for (size_t k = 0; k < 3; ++k) {
    links[k]->set_mass_kg(l[k].mass);
    links[k]->set_inertia_kg_m2(l[k].inertia);
    links[k]->set_length_m(l[k].length);
    links[k]->set_com_distance_m(l[k].com_distance);
    links[k]->set_stiffness_n_per_m(l[k].stiffness);
    links[k]->set_viscosity_n_s_per_m(l[k].viscosity);
  }
  const auto hinges = MutableHinges(&m);
  for (size_t j = 0; j < 6; ++j) {
    hinges[j]->set_friction_radius_m(p.hinges[j].friction_radius);
    hinges[j]->set_friction_torque_nm(p.hinges[j].friction_torque);
  }

  const FrictionLawParameters& f = p.friction_law;
  v1::FrictionLaw& law = *m.mutable_friction_law();
  law.set_kind(f.kind == FrictionLawKind::kRegularised ? v1::FRICTION_LAW_REGULARISED
               : f.kind == FrictionLawKind::kStickSlip ? v1::FRICTION_LAW_STICK_SLIP
                                                       : v1::FRICTION_LAW_KINETIC_COULOMB);
  law.set_static_ratio(f.static_ratio);
  law.set_stiction_velocity_rad_s(f.stiction_velocity);
  law.set_transition_velocity_rad_s(f.transition_velocity);

  const InitialCondition& ic = scenario.initial;
  if (ic.kind == InitialCondition::Kind::kExplicit) {
    v1::ExplicitState& e = *out.mutable_initial()->mutable_explicit_state();
    e.set_phi1_deg(RadiansToDegrees(ic.position[0]));
    e.set_l1_m(ic.position[1]);
    e.set_phi7_deg(RadiansToDegrees(ic.position[2]));
    e.set_phi1_dot_rad_s(ic.velocity[0]);
    e.set_l1_dot_m_s(ic.velocity[1]);
    e.set_phi7_dot_rad_s(ic.velocity[2]);
  } else {
    v1::Equilibrium& e = *out.mutable_initial()->mutable_equilibrium();
    e.set_phi1_deg(RadiansToDegrees(ic.phi1_0));
    e.set_l1_offset_m(ic.l1_offset);
    e.set_phi7_offset_deg(RadiansToDegrees(ic.phi7_offset));
    e.set_start_short_by_delta_l(false);  // already in l1_offset
    e.set_phi1_dot_rad_s(ic.velocity[0]);
    e.set_l1_dot_m_s(ic.velocity[1]);
    e.set_phi7_dot_rad_s(ic.velocity[2]);
  }

  const SolverOptions& o = scenario.solver;
  v1::SolverOptions& so = *out.mutable_solver();
  so.set_friction_method(o.friction_method == FrictionMethod::kNewton
                             ? v1::FRICTION_METHOD_NEWTON
                             : v1::FRICTION_METHOD_FIXED_POINT);
  so.set_formulation(o.formulation == DynamicsFormulation::kNewtonEuler
                         ? v1::FORMULATION_NEWTON_EULER
                         : v1::FORMULATION_LAGRANGE);
  so.set_integrator(o.integrator == IntegratorKind::kDormandPrince45
                        ? v1::INTEGRATOR_DORMAND_PRINCE_45
                        : v1::INTEGRATOR_RK4);
  so.set_friction_tolerance_nm(o.friction_tolerance);
  so.set_friction_max_iterations(static_cast<uint32_t>(o.friction_max_iterations));
  so.set_step_s(o.step);
  so.set_relative_tolerance(o.relative_tolerance);
  so.set_absolute_tolerance(o.absolute_tolerance);
  so.set_max_step_s(o.max_step);
  so.set_min_step_s(o.min_step);
  so.set_max_step_attempts(o.max_step_attempts);

  const StopCondition& st = scenario.stop;
  v1::StopCondition& sm = *out.mutable_stop();
  switch (st.kind) {
    case StopCondition::Kind::kSemicycles:
      sm.set_kind(v1::STOP_SEMICYCLES);
      break;
    case StopCondition::Kind::kFinalTime:
      sm.set_kind(v1::STOP_FINAL_TIME);
      break;
    case StopCondition::Kind::kAtRest:
      sm.set_kind(v1::STOP_AT_REST);
      break;
    case StopCondition::Kind::kFirstSemicycle:
      sm.set_kind(v1::STOP_FIRST_SEMICYCLE);
      break;
  }
  sm.set_semicycles(static_cast<uint32_t>(st.semicycles));
  sm.set_final_time_s(st.final_time);
  sm.set_max_time_s(st.max_time);
  return out;
}

namespace {

// What `requested` asked for (scenario.proto, Provenance).
v1::Provenance ProvenanceOf(const v1::Scenario& requested) {
  if (requested.has_provenance()) return requested.provenance();  // already resolved once
  v1::Provenance p;
  const Result<Preset> preset = ParsePreset(requested.preset());
  p.set_preset(std::string(PresetName(preset.ok() ? *preset : Preset::kAsPrinted)));
  const v1::Model& m = requested.model();
  p.set_delta_l_m(m.delta_l_m());
  p.set_delta_b_m(m.delta_b_m());
  if (m.has_damping_factor()) p.set_damping_factor(m.damping_factor());
  if (m.has_viscosity_n_s_per_m()) p.set_viscosity_n_s_per_m(m.viscosity_n_s_per_m());
  const v1::Equilibrium& e = requested.initial().equilibrium();
  const bool equilibrium = !requested.initial().has_explicit_state();
  p.set_start_short_by_delta_l(equilibrium && (e.has_start_short_by_delta_l()
                                                   ? e.start_short_by_delta_l()
                                                   : p.preset() == "paper_reproduction"));
  return p;
}

}  // namespace

v1::Scenario ResolvedMessage(const v1::Scenario& requested, const Scenario& resolved) {
  v1::Scenario out = ToMessage(resolved, requested.label());
  *out.mutable_provenance() = ProvenanceOf(requested);
  // Every value is explicit (start_short_by_delta_l = false), so naming the
  // requested preset only tells the defaults' origin; it resolves the same.
  out.set_preset(out.provenance().preset());
  return out;
}

}  // namespace swingplate::convert
