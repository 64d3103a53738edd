// Field paths: canonical paths and aliases, setting and reading numeric
// scenario fields by name (sweep axes), the "unset means" values used as the
// base of sensitivities, and reading summary values by path.
#include "convert/field_paths.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "convert/model_info.h"
#include "convert/scenario_conversion.h"
#include "scenario_test_support.h"

namespace swingplate::convert {
namespace {

using testing::Message;

std::string ErrorField(const Result<std::string>& r) {
  return r.ok() ? "(accepted)" : r.status().field();
}

TEST(CanonicalPath, AliasesResolveToTheirFields) {
  const std::pair<const char*, const char*> expected[] = {
      {"stiffness", "model.stiffness_n_per_m"},
      {"damping", "model.damping_factor"},
      {"viscosity", "model.viscosity_n_s_per_m"},
      {"dl", "model.delta_l_m"},
      {"db", "model.delta_b_m"},
      {"r", "model.friction_radius_m"},
      {"m0", "model.friction_torque_nm"},
      {"phi1", "initial.equilibrium.phi1_deg"},
      {"step", "solver.step_s"},
      {"mass", "model.plate.mass_kg"},
  };
  for (const auto& [alias, path] : expected) {
    Result<std::string> c = CanonicalScenarioPath(alias, "axes[0].field");
    ASSERT_TRUE(c.ok()) << alias << ": " << c.status().message();
    EXPECT_EQ(*c, path);
  }
  // Every alias of the table names a numeric field.
  for (const auto& [alias, path] : ScenarioAliases()) {
    Result<std::string> c = CanonicalScenarioPath(alias, "x");
    ASSERT_TRUE(c.ok()) << alias;
    EXPECT_EQ(*c, path);
  }
  Result<std::string> p = CanonicalScenarioPath("model.link2.length_m", "x");
  ASSERT_TRUE(p.ok());
  EXPECT_EQ(*p, "model.link2.length_m");
}

TEST(CanonicalPath, ErrorsNameTheCallersField) {
  EXPECT_EQ(ErrorField(CanonicalScenarioPath("model.bogus", "sweep.axes[1].field")),
            "sweep.axes[1].field");
  EXPECT_EQ(ErrorField(CanonicalScenarioPath("stifness", "axis")), "axis");
  EXPECT_EQ(ErrorField(CanonicalScenarioPath("", "axis")), "axis");
  // Non-numeric fields.
  EXPECT_EQ(ErrorField(CanonicalScenarioPath("preset", "axis")), "axis");
  EXPECT_EQ(ErrorField(CanonicalScenarioPath("label", "axis")), "axis");
  EXPECT_EQ(ErrorField(CanonicalScenarioPath("model.link1", "axis")), "axis");
  EXPECT_EQ(ErrorField(CanonicalScenarioPath("solver.friction_method", "axis")), "axis");
  EXPECT_EQ(ErrorField(CanonicalScenarioPath("initial.equilibrium.start_short_by_delta_l", "axis")),
            "axis");
  // Paths that go on past a scalar.
  EXPECT_EQ(ErrorField(CanonicalScenarioPath("model.stiffness_n_per_m.x", "axis")), "axis");
  Result<std::string> r = CanonicalScenarioPath("model.link2.lenght_m", "axis");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.status().rule().find("lenght_m"), std::string::npos) << r.status().rule();
  Result<std::string> b =
      CanonicalScenarioPath("initial.equilibrium.start_short_by_delta_l", "axis");
  ASSERT_FALSE(b.ok());
  EXPECT_NE(b.status().rule().find("not a numeric field"), std::string::npos) << b.status().rule();
}

TEST(SetScenarioNumber, CreatesParentsAndResolves) {
  v1::Scenario m;
  ASSERT_TRUE(SetScenarioNumber(&m, "model.link2.length_m", 1.5, "f").ok());
  ASSERT_TRUE(SetScenarioNumber(&m, "phi1", 20.0, "f").ok());
  ASSERT_TRUE(SetScenarioNumber(&m, "stiffness", 2e8, "f").ok());
  ASSERT_TRUE(SetScenarioNumber(&m, "solver.friction_max_iterations", 50, "f").ok());
  EXPECT_EQ(m.model().link2().length_m(), 1.5);
  EXPECT_EQ(m.initial().equilibrium().phi1_deg(), 20.0);
  EXPECT_EQ(m.model().stiffness_n_per_m(), 2e8);
  EXPECT_EQ(m.solver().friction_max_iterations(), 50u);
  const Scenario s = *ResolveScenario(m);
  EXPECT_EQ(s.parameters.links[1].length, 1.5);
  EXPECT_EQ(s.parameters.links[0].stiffness, 2e8);
  EXPECT_EQ(s.solver.friction_max_iterations, 50);
}

TEST(SetScenarioNumber, SelectsTheOneofBranch) {
  v1::Scenario m = Message(R"({"initial": {"equilibrium": {"phi1_deg": 10}}})");
  ASSERT_TRUE(SetScenarioNumber(&m, "initial.explicit_state.l1_m", 1.0005, "f").ok());
  EXPECT_TRUE(m.initial().has_explicit_state());
  EXPECT_FALSE(m.initial().has_equilibrium());
}

TEST(SetScenarioNumber, IntegerFieldsNeedIntegers) {
  v1::Scenario m;
  Status s = SetScenarioNumber(&m, "solver.friction_max_iterations", 2.5, "axes[0]");
  EXPECT_EQ(s.field(), "axes[0]");
  EXPECT_FALSE(SetScenarioNumber(&m, "stop.semicycles", -1, "f").ok());
  EXPECT_FALSE(SetScenarioNumber(&m, "stop.semicycles", 5e9, "f").ok());
  EXPECT_FALSE(m.stop().has_semicycles());
  EXPECT_EQ(SetScenarioNumber(&m, "label", 1, "f").field(), "f");
  EXPECT_EQ(SetScenarioNumber(&m, "nope", 1, "g").field(), "g");
}

TEST(SetScenarioNumber, ViscosityReplacesDampingFactorAtTheSameLevel) {
  v1::Scenario m =
      Message(R"({"model": {"damping_factor": 0.2, "link1": {"viscosity_n_s_per_m": 100}}})");
  ASSERT_TRUE(SetScenarioNumber(&m, "viscosity", 5e4, "f").ok());
  EXPECT_FALSE(m.model().has_damping_factor());
  ASSERT_TRUE(SetScenarioNumber(&m, "model.link1.damping_factor", 0.05, "f").ok());
  EXPECT_FALSE(m.model().link1().has_viscosity_n_s_per_m());
  Result<Scenario> s = ResolveScenario(m);
  ASSERT_TRUE(s.ok()) << s.status().message();
  EXPECT_EQ(s->parameters.links[1].viscosity, 5e4);
  EXPECT_NEAR(s->parameters.links[0].viscosity, 2 * 0.05 * std::sqrt(3 * 5e8 * 3000.0) / 3, 1e-9);
}

TEST(GetScenarioNumber, SetValuesAndDocumentedDefaults) {
  const v1::Scenario m = Message(R"({"preset": "paper_reproduction", "model": {"delta_l_m": 1e-4,
      "stiffness_n_per_m": 2e8, "link3": {"damping_factor": 0.3}}})");
  auto get = [&m](const char* path) {
    Result<double> v = GetScenarioNumber(m, path);
    EXPECT_TRUE(v.ok()) << path << ": " << v.status().message();
    return v.ok() ? *v : std::nan("");
  };
  EXPECT_EQ(get("dl"), 1e-4);
  EXPECT_EQ(get("stiffness"), 2e8);
  EXPECT_EQ(get("model.link3.damping_factor"), 0.3);
  EXPECT_EQ(get("model.link1.stiffness_n_per_m"), 2e8);  // from the uniform value
  EXPECT_NEAR(get("damping"), 0.1, 1e-15);
  EXPECT_NEAR(get("viscosity"), 2 * 0.1 * std::sqrt(3 * 2e8 * 3000.0) / 3, 1e-8);
  EXPECT_NEAR(get("model.link1.inertia_kg_m2"), 0.714, 1e-12);
  EXPECT_EQ(get("model.link2.length_m"), 1.0);             // before Dl
  EXPECT_EQ(get("initial.equilibrium.l1_offset_m"), 0.0);  // the -Dl shift is separate
  EXPECT_EQ(get("phi1"), -30.0);
  EXPECT_EQ(get("initial.explicit_state.l1_m"), 1.0);
  EXPECT_EQ(get("step"), 1e-3);
  EXPECT_EQ(get("solver.friction_max_iterations"), 100.0);
  EXPECT_EQ(get("stop.semicycles"), 1.0);
  EXPECT_EQ(get("m4"), 3000.0);
  EXPECT_FALSE(GetScenarioNumber(m, "preset").ok());
  EXPECT_FALSE(GetScenarioNumber(m, "model.nothing").ok());
  // An invalid scenario has no resolved defaults.
  EXPECT_FALSE(GetScenarioNumber(Message(R"({"preset": "bogus"})"), "stiffness").ok());
}

// Setting any field to the value GetScenarioNumber reports leaves the resolved
// scenario unchanged: what a sensitivity's base point must satisfy.
TEST(GetScenarioNumber, SettingTheReportedValueChangesNothing) {
  const char* bases[] = {
      "{}",
      R"({"preset": "paper_reproduction", "model": {"delta_l_m": 1e-4, "delta_b_m": 0.5, "damping_factor": 0.2}})",
      R"({"model": {"viscosity_n_s_per_m": 9e4, "friction_radius_m": 0.05,
          "link2": {"stiffness_n_per_m": 1e8, "damping_factor": 0.3}, "hinge3": {"friction_torque_nm": 50}},
          "initial": {"equilibrium": {"phi1_deg": 20, "start_short_by_delta_l": true}}})",
      R"({"initial": {"explicit_state": {"phi1_dot_rad_s": 0.1}}, "stop": {"kind": "STOP_FINAL_TIME", "final_time_s": 1}})",
  };
  const v1::ModelInfo info = BuildModelInfo();
  for (const char* json : bases) {
    const v1::Scenario base = Message(json);
    const Result<Scenario> expected = ResolveScenario(base);
    ASSERT_TRUE(expected.ok()) << json;
    for (const v1::ParameterInfo& p : info.parameters()) {
      // Setting a field of the other initial-condition kind switches the kind.
      const bool explicit_field = p.field().rfind("initial.explicit_state.", 0) == 0;
      const bool equilibrium_field = p.field().rfind("initial.equilibrium.", 0) == 0;
      if ((explicit_field && !base.initial().has_explicit_state()) ||
          (equilibrium_field && base.initial().has_explicit_state()))
        continue;
      SCOPED_TRACE(std::string(json) + " / " + p.field());
      Result<double> value = GetScenarioNumber(base, p.field());
      ASSERT_TRUE(value.ok()) << value.status().message();
      v1::Scenario changed = base;
      ASSERT_TRUE(SetScenarioNumber(&changed, p.field(), *value, p.field()).ok());
      Result<Scenario> got = ResolveScenario(changed);
      ASSERT_TRUE(got.ok()) << got.status().message();
      testing::ExpectSameScenario(*expected, *got, 1e-14);
    }
  }
}

v1::Summary SampleSummary() {
  Summary s;
  s.delta_phi1 = 21.92;
  s.tau = 1.016;
  s.stats.steps = 1016;
  s.initial.position = Vector3(-0.5, 1.00001, 0.0);
  s.semicycle_end_times = {1.016, 2.03};
  for (int c = kForceChannelFirst; c <= kForceChannelLast; ++c) {
    s.forces[static_cast<size_t>(c - kForceChannelFirst)].max = 1000.0 + c;
    s.forces[static_cast<size_t>(c - kForceChannelFirst)].min = -1000.0 - c;
  }
  s.members[1].maximum = 30184.2;
  return ToMessage(s);
}

TEST(GetSummaryNumber, ReadsScalarsNestedFieldsAndChannels) {
  const v1::Summary m = SampleSummary();
  auto get = [&m](const char* path) {
    Result<double> v = GetSummaryNumber(m, path, "outputs[0]");
    EXPECT_TRUE(v.ok()) << path << ": " << v.status().message();
    return v.ok() ? *v : std::nan("");
  };
  EXPECT_EQ(get("delta_phi1_percent"), 21.92);
  EXPECT_EQ(get("tau_s"), 1.016);
  EXPECT_EQ(get("stats.steps"), 1016.0);
  EXPECT_EQ(get("initial.l1_m"), 1.00001);
  EXPECT_EQ(get("forces.N2.max"), 1000.0 + static_cast<int>(kN2));
  EXPECT_EQ(get("forces.M6.min"), -1000.0 - static_cast<int>(kM6));
  EXPECT_EQ(get("forces.0.max"), 1000.0 + static_cast<int>(kN1));  // by index
  EXPECT_EQ(get("members.N4.maximum_n"), 30184.2);
  EXPECT_EQ(get("semicycle_end_times_s.1"), 2.03);
}

TEST(GetSummaryNumber, ErrorsNameTheCallersField) {
  const v1::Summary m = SampleSummary();
  for (const char* bad :
       {"bogus", "forces", "forces.X9.max", "forces.N2", "forces.N2.channel", "members.N2.nope",
        "status", "message", "semicycle_complete", "semicycle_end_times_s.2",
        "semicycle_end_times_s.x", "tau_s.x", "stats", ""}) {
    Result<double> v = GetSummaryNumber(m, bad, "sensitivity.outputs[3]");
    EXPECT_FALSE(v.ok()) << bad;
    if (!v.ok()) {
      EXPECT_EQ(v.status().field(), "sensitivity.outputs[3]") << bad;
    }
  }
}

}  // namespace
}  // namespace swingplate::convert
