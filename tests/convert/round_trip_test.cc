// ToMessage(Scenario) states every field, and resolving it gives the same
// solver scenario bit for bit: ResolveScenario(ToMessage(s)) == s. Checked on
// random valid messages (random presets, overrides, damping given either way,
// both initial-condition kinds, all solver options) and through JSON.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include "convert/angles.h"
#include "convert/field_paths.h"
#include "convert/scenario_conversion.h"
#include "scenario_test_support.h"

namespace swingplate::convert {
namespace {

using testing::ExpectSameScenario;

class RandomScenarios {
 public:
  explicit RandomScenarios(unsigned seed) : rng_(seed) {}

  v1::Scenario Next() {
    v1::Scenario m;
    if (Coin()) m.set_preset(Coin() ? "paper_reproduction" : "as_printed");
    v1::Model& model = *m.mutable_model();
    if (Coin()) model.set_delta_l_m(Uniform(-1e-4, 1e-4));
    if (Coin()) model.set_delta_b_m(Uniform(0.0, 0.5));
    if (Coin()) model.set_stiffness_n_per_m(std::exp(Uniform(std::log(5e7), std::log(6.5e8))));
    if (Coin()) {
      if (Coin()) {
        model.set_damping_factor(Uniform(0.005, 0.3));
      } else {
        model.set_viscosity_n_s_per_m(Uniform(1e3, 3e5));
      }
    }
    if (Coin()) model.set_friction_radius_m(Uniform(0.0, 0.05));
    if (Coin()) model.set_friction_torque_nm(Uniform(0.0, 100.0));
    if (Coin()) model.set_gravity_m_s2(Uniform(9.7, 9.9));
    if (Coin()) {
      v1::FrictionLaw& f = *model.mutable_friction_law();
      f.set_kind(Coin() ? v1::FRICTION_LAW_REGULARISED : v1::FRICTION_LAW_KINETIC_COULOMB);
      if (Coin()) f.set_static_ratio(Uniform(1.0, 2.0));
      if (Coin()) f.set_stiction_velocity_rad_s(Uniform(1e-4, 1e-2));
      if (Coin()) f.set_transition_velocity_rad_s(Uniform(1e-2, 2e-2));
    }
    if (Coin()) {
      v1::Plate& p = *model.mutable_plate();
      if (Coin()) p.set_mass_kg(Uniform(1000, 4000));
      if (Coin()) p.set_inertia_kg_m2(Uniform(500, 2000));
      if (Coin()) p.set_b1_m(Uniform(0.8, 1.2));
      if (Coin()) p.set_b2_m(Uniform(0.8, 1.2));
      if (Coin()) p.set_b3_m(Uniform(0.5, 1.5));
      if (Coin()) p.set_b4_m(Uniform(-0.5, 0.5));
    }
    v1::Link* links[3] = {model.mutable_link1(), model.mutable_link2(), model.mutable_link3()};
    for (v1::Link* l : links) {
      if (Coin()) continue;
      if (Coin()) l->set_mass_kg(Uniform(1, 10));
      if (Coin()) l->set_inertia_kg_m2(Uniform(0, 1));
      if (Coin()) l->set_length_m(Uniform(0.95, 1.05));
      if (Coin()) l->set_com_distance_m(Uniform(0.2, 0.8));
      if (Coin()) l->set_stiffness_n_per_m(Uniform(5e7, 6.5e8));
      if (Coin()) {
        if (Coin()) {
          l->set_damping_factor(Uniform(0.0, 0.3));
        } else {
          l->set_viscosity_n_s_per_m(Uniform(0, 3e5));
        }
      }
    }
    v1::Hinge* hinges[6] = {model.mutable_hinge1(), model.mutable_hinge2(), model.mutable_hinge3(),
                            model.mutable_hinge4(), model.mutable_hinge5(), model.mutable_hinge6()};
    for (v1::Hinge* h : hinges) {
      if (Coin()) h->set_friction_radius_m(Uniform(0.0, 0.05));
      if (Coin()) h->set_friction_torque_nm(Uniform(0.0, 100.0));
    }
    if (Coin()) {
      v1::Equilibrium& e = *m.mutable_initial()->mutable_equilibrium();
      if (Coin()) e.set_phi1_deg(Uniform(-60, 60));
      if (Coin()) e.set_l1_offset_m(Uniform(-1e-4, 1e-4));
      if (Coin()) e.set_phi7_offset_deg(Uniform(-1, 1));
      if (Coin()) e.set_start_short_by_delta_l(Coin());
      if (Coin()) e.set_phi1_dot_rad_s(Uniform(-1, 1));
      if (Coin()) e.set_l1_dot_m_s(Uniform(-1e-3, 1e-3));
      if (Coin()) e.set_phi7_dot_rad_s(Uniform(-0.1, 0.1));
    } else if (Coin()) {
      v1::ExplicitState& e = *m.mutable_initial()->mutable_explicit_state();
      if (Coin()) e.set_phi1_deg(Uniform(-60, 60));
      if (Coin()) e.set_l1_m(Uniform(1.0, 1.001));
      if (Coin()) e.set_phi7_deg(Uniform(-1, 1));
      if (Coin()) e.set_phi1_dot_rad_s(Uniform(-1, 1));
      if (Coin()) e.set_l1_dot_m_s(Uniform(-1e-3, 1e-3));
      if (Coin()) e.set_phi7_dot_rad_s(Uniform(-0.1, 0.1));
    }
    v1::SolverOptions& o = *m.mutable_solver();
    o.set_friction_method(static_cast<v1::FrictionMethod>(Integer(0, 2)));
    o.set_integrator(static_cast<v1::Integrator>(Integer(0, 2)));
    o.set_formulation(static_cast<v1::Formulation>(Integer(0, 2)));
    if (Coin()) o.set_friction_tolerance_nm(Uniform(1e-12, 1e-6));
    if (Coin()) o.set_friction_max_iterations(static_cast<uint32_t>(Integer(1, 10000)));
    if (Coin()) o.set_step_s(Uniform(1e-5, 1e-2));
    if (Coin()) o.set_relative_tolerance(Uniform(1e-12, 1e-4));
    if (Coin()) o.set_absolute_tolerance(Uniform(1e-14, 1e-6));
    if (Coin()) o.set_max_step_s(Uniform(1e-4, 0.1));
    if (Coin()) o.set_min_step_s(Uniform(1e-12, 1e-4));  // <= the smallest max_step above
    if (Coin()) o.set_max_step_attempts(Coin() ? 1'000'000'000'000'000u : 1u + rng_() % 1'000'000u);
    v1::StopCondition& st = *m.mutable_stop();
    st.set_kind(static_cast<v1::StopKind>(Integer(0, 3)));
    if (Coin()) st.set_semicycles(static_cast<uint32_t>(Integer(1, 1000)));
    // STOP_FINAL_TIME requires its final time.
    if (Coin() || st.kind() == v1::STOP_FINAL_TIME) st.set_final_time_s(Uniform(0.01, 10));
    if (Coin()) st.set_max_time_s(Uniform(1, 100));
    if (Coin()) m.set_label("random " + std::to_string(Integer(0, 1000)));
    return m;
  }

 private:
  bool Coin() { return std::bernoulli_distribution(0.5)(rng_); }
  double Uniform(double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(rng_);
  }
  int Integer(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng_); }

  std::mt19937 rng_;
};

TEST(RoundTrip, ResolveOfToMessageIsTheSameScenario) {
  RandomScenarios random(20261213);
  for (int i = 0; i < 300; ++i) {
    const v1::Scenario message = random.Next();
    SCOPED_TRACE(message.ShortDebugString());
    Result<Scenario> s = ResolveScenario(message);
    ASSERT_TRUE(s.ok()) << s.status().message();
    const v1::Scenario explicit_message = ToMessage(*s, message.label());
    EXPECT_EQ(explicit_message.label(), message.label());
    Result<Scenario> again = ResolveScenario(explicit_message);
    ASSERT_TRUE(again.ok()) << again.status().message();
    ExpectSameScenario(*s, *again);

    // The message is explicit enough that naming the other preset changes nothing.
    v1::Scenario renamed = explicit_message;
    renamed.set_preset("paper_reproduction");
    Result<Scenario> under_other_preset = ResolveScenario(renamed);
    ASSERT_TRUE(under_other_preset.ok()) << under_other_preset.status().message();
    ExpectSameScenario(*s, *under_other_preset);

    // And through the JSON text (shortest round-trip doubles).
    Result<v1::Scenario> parsed = ScenarioFromJson(ToJson(explicit_message, i % 2 == 0));
    ASSERT_TRUE(parsed.ok()) << parsed.status().message();
    Result<Scenario> from_json = ResolveScenario(*parsed);
    ASSERT_TRUE(from_json.ok()) << from_json.status().message();
    ExpectSameScenario(*s, *from_json);
  }
}

TEST(RoundTrip, EveryFieldIsExplicit) {
  const v1::Scenario m =
      ToMessage(testing::Resolve(R"({"preset": "paper_reproduction", "model": {"delta_l_m": 1e-4,
      "damping_factor": 0.2, "link2": {"stiffness_n_per_m": 1e8}}})"));
  const v1::Model& model = m.model();
  EXPECT_TRUE(model.has_delta_l_m());
  EXPECT_EQ(model.delta_l_m(), 0.0);
  EXPECT_EQ(model.delta_b_m(), 0.0);
  EXPECT_TRUE(model.has_gravity_m_s2());
  EXPECT_FALSE(model.has_damping_factor());  // viscosities, not damping factors
  // Members differ in stiffness and viscosity: no uniform value is claimed.
  EXPECT_FALSE(model.has_stiffness_n_per_m());
  EXPECT_FALSE(model.has_viscosity_n_s_per_m());
  EXPECT_TRUE(model.has_friction_radius_m());
  // Reflection: every field of the plate, links (but damping_factor) and hinges is set.
  const google::protobuf::Message* members[] = {
      &model.plate(),  &model.link1(),  &model.link2(),  &model.link3(),  &model.hinge1(),
      &model.hinge2(), &model.hinge3(), &model.hinge4(), &model.hinge5(), &model.hinge6()};
  for (const google::protobuf::Message* member : members) {
    const auto& type = *member->GetDescriptor();
    for (int f = 0; f < type.field_count(); ++f) {
      const bool expected = type.field(f)->name() != "damping_factor";
      EXPECT_EQ(member->GetReflection()->HasField(*member, type.field(f)), expected)
          << type.name() << "." << type.field(f)->name();
    }
  }
  EXPECT_DOUBLE_EQ(model.link2().length_m(), 1.0001);
  EXPECT_NEAR(model.link2().viscosity_n_s_per_m(), 2 * 0.2 * std::sqrt(3 * 1e8 * 3000.0) / 3, 1e-8);
  ASSERT_TRUE(m.initial().has_equilibrium());
  const v1::Equilibrium& e = m.initial().equilibrium();
  EXPECT_TRUE(e.has_phi1_deg() && e.has_l1_offset_m() && e.has_phi7_offset_deg() &&
              e.has_start_short_by_delta_l() && e.has_phi1_dot_rad_s() && e.has_l1_dot_m_s() &&
              e.has_phi7_dot_rad_s());
  EXPECT_EQ(e.phi1_deg(), -30.0);  // printed as typed, not -29.999999999999996
  EXPECT_EQ(e.l1_offset_m(), -1e-4);
  EXPECT_FALSE(e.start_short_by_delta_l());
  const v1::SolverOptions& o = m.solver();
  EXPECT_EQ(o.friction_method(), v1::FRICTION_METHOD_FIXED_POINT);
  EXPECT_EQ(o.integrator(), v1::INTEGRATOR_RK4);
  EXPECT_EQ(o.formulation(), v1::FORMULATION_LAGRANGE);
  EXPECT_TRUE(o.has_friction_tolerance_nm() && o.has_friction_max_iterations() && o.has_step_s() &&
              o.has_relative_tolerance() && o.has_absolute_tolerance() && o.has_max_step_s() &&
              o.has_min_step_s());
  EXPECT_EQ(m.stop().kind(), v1::STOP_FIRST_SEMICYCLE);
  EXPECT_TRUE(m.stop().has_semicycles() && m.stop().has_final_time_s() &&
              m.stop().has_max_time_s());
}

// Issue 11.4: the resolved scenario keeps what was asked for, and its values
// from presets are the exact decimals.
TEST(RoundTrip, ResolvedMessageKeepsTheProvenance) {
  const char* json = R"({"preset": "paper_reproduction", "label": "variant A",
      "model": {"delta_l_m": 1e-4, "delta_b_m": 0.5, "damping_factor": 0.2}})";
  const v1::Scenario request = testing::Message(json);
  const Scenario resolved = testing::Resolve(json);
  const v1::Scenario m = ResolvedMessage(request, resolved);
  EXPECT_EQ(m.label(), "variant A");
  const v1::Provenance& p = m.provenance();
  EXPECT_EQ(p.preset(), "paper_reproduction");
  EXPECT_EQ(p.delta_l_m(), 1e-4);
  EXPECT_EQ(p.delta_b_m(), 0.5);
  ASSERT_TRUE(p.has_damping_factor());
  EXPECT_EQ(p.damping_factor(), 0.2);
  EXPECT_FALSE(p.has_viscosity_n_s_per_m());
  EXPECT_TRUE(p.start_short_by_delta_l());
  // Preset values as the decimals they are, not 0.7139999999999418.
  EXPECT_EQ(m.model().link1().inertia_kg_m2(), 0.714);
  EXPECT_NE(ToJson(m).find("\"inertia_kg_m2\": 0.714,"), std::string::npos) << ToJson(m);
  // Re-run from the resolved message: the same scenario, the same provenance.
  Result<Scenario> again = ResolveScenario(m);
  ASSERT_TRUE(again.ok()) << again.status().message();
  testing::ExpectSameScenario(*again, resolved);
  EXPECT_EQ(ResolvedMessage(m, *again).provenance().SerializeAsString(), p.SerializeAsString());
}

TEST(RoundTrip, ProvenanceIsNotAParameter) {
  // Ignored on input: a provenance that contradicts the values changes nothing.
  v1::Scenario m = testing::Message(R"({"provenance": {"delta_l_m": 5, "preset": "bogus"}})");
  Result<Scenario> s = ResolveScenario(m);
  ASSERT_TRUE(s.ok()) << s.status().message();
  testing::ExpectSameScenario(*s, testing::Resolve("{}"));
  // Sweep axes / --set / sensitivities refuse its paths.
  Result<std::string> path = CanonicalScenarioPath("provenance.delta_l_m", "sweep.axes[0].field");
  ASSERT_FALSE(path.ok());
  EXPECT_EQ(path.status().field(), "sweep.axes[0].field");
  EXPECT_NE(path.status().rule().find("informational"), std::string::npos);
}

TEST(RoundTrip, ExplicitStateFromSolverStruct) {
  Scenario s;
  s.parameters = PresetParameters(Preset::kAsPrinted);
  s.initial.kind = InitialCondition::Kind::kExplicit;
  s.initial.position = Vector3(DegreesToRadians(-25.0), 1.0002, DegreesToRadians(0.3));
  s.initial.velocity = Vector3(0.25, -1e-3, 0.01);
  s.stop.kind = StopCondition::Kind::kFinalTime;
  s.stop.final_time = 0.5;
  const v1::Scenario m = ToMessage(s, "explicit");
  ASSERT_TRUE(m.initial().has_explicit_state());
  EXPECT_EQ(m.initial().explicit_state().phi1_deg(), -25.0);
  EXPECT_EQ(m.initial().explicit_state().phi7_deg(), 0.3);
  Result<Scenario> again = ResolveScenario(m);
  ASSERT_TRUE(again.ok()) << again.status().message();
  ExpectSameScenario(s, *again);
}

TEST(RoundTrip, ArbitraryRadiansComeBackWithinOneUlp) {
  // Not every double in radians is (degrees * pi/180) for some double degrees
  // value, so angles that did not come from degrees can move by one ulp.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> angle(-1.5, 1.5);
  int exact = 0;
  for (int i = 0; i < 2000; ++i) {
    const double radians = angle(rng);
    const double back = DegreesToRadians(RadiansToDegrees(radians));
    EXPECT_LE(std::abs(back - radians), std::nextafter(std::abs(radians), 10.0) - std::abs(radians))
        << radians;
    exact += back == radians;
    // Values that did come from degrees always return exactly.
    const double from_degrees = DegreesToRadians(angle(rng) * 60.0);
    EXPECT_EQ(DegreesToRadians(RadiansToDegrees(from_degrees)), from_degrees);
  }
  EXPECT_GT(exact, 1600);  // about 91 % are exact
}

}  // namespace
}  // namespace swingplate::convert
