// Invalid scenarios are rejected with InvalidArgument naming the proto field
// path the user typed (issue 2, "Invalid scenarios"), whether the rule is a
// message-level one, a json_util parse error or the solver's ValidateScenario.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "convert/scenario_conversion.h"
#include "scenario_test_support.h"
#include "status/problem_list.h"

namespace swingplate::convert {
namespace {

using testing::Message;
using testing::RejectedField;

struct InvalidCase {
  const char* name;
  const char* json;
  const char* field;  // expected Status::field()
};

class InvalidScenarioTest : public ::testing::TestWithParam<InvalidCase> {};

TEST_P(InvalidScenarioTest, RejectedNamingTheField) {
  const InvalidCase& c = GetParam();
  Result<v1::Scenario> message = ScenarioFromJson(c.json);
  if (!message.ok()) {  // rejected while parsing
    EXPECT_EQ(message.status().code(), StatusCode::kInvalidArgument);
    EXPECT_EQ(message.status().field(), c.field) << message.status().message();
    return;
  }
  EXPECT_EQ(RejectedField(*message), c.field) << c.json;
}

const InvalidCase kInvalidCases[] = {
    // Non-finite values (JSON "NaN" / "Infinity" parse; the converter rejects them).
    {"NanStiffness", R"({"model": {"stiffness_n_per_m": "NaN"}})", "model.stiffness_n_per_m"},
    {"NanLinkLength", R"({"model": {"link2": {"length_m": "NaN"}}})", "model.link2.length_m"},
    {"InfinitePlateMass", R"({"model": {"plate": {"mass_kg": "Infinity"}}})",
     "model.plate.mass_kg"},
    {"NanPhi1", R"({"initial": {"equilibrium": {"phi1_deg": "NaN"}}})",
     "initial.equilibrium.phi1_deg"},
    {"NanDeltaL", R"({"model": {"delta_l_m": "NaN"}})", "model.delta_l_m"},
    // Negative or zero masses and lengths.
    {"NegativePlateMass", R"({"model": {"plate": {"mass_kg": -3000}}})", "model.plate.mass_kg"},
    {"NegativeLinkMass", R"({"model": {"link3": {"mass_kg": -5}}})", "model.link3.mass_kg"},
    {"ZeroLinkLength", R"({"model": {"link2": {"length_m": 0}}})", "model.link2.length_m"},
    {"ZeroLengthThroughDeltaL", R"({"model": {"delta_l_m": -1}})", "model.delta_l_m"},
    {"ComBeyondLink", R"({"model": {"link1": {"com_distance_m": 1.5}}})",
     "model.link1.com_distance_m"},
    {"ZeroPlateInertia", R"({"model": {"plate": {"inertia_kg_m2": 0}}})",
     "model.plate.inertia_kg_m2"},
    // Step size.
    {"ZeroStep", R"({"solver": {"step_s": 0}})", "solver.step_s"},
    {"NegativeStep", R"({"solver": {"step_s": -0.001}})", "solver.step_s"},
    {"HugeStep", R"({"solver": {"step_s": 0.2}})", "solver.step_s"},
    {"ZeroMinStep",
     R"({"solver": {"integrator": "INTEGRATOR_DORMAND_PRINCE_45", "min_step_s": 0}})",
     "solver.min_step_s"},
    {"MinStepAboveMaxStep",
     R"({"solver": {"integrator": "INTEGRATOR_DORMAND_PRINCE_45", "min_step_s": 2e-3, "max_step_s": 1e-3}})",
     "solver.min_step_s"},
    // Step budget: 1..1e15 attempts (exact as doubles).
    {"ZeroStepBudget", R"({"solver": {"max_step_attempts": 0}})", "solver.max_step_attempts"},
    {"StepBudgetAbove1e15", R"({"solver": {"max_step_attempts": "1000000000000001"}})",
     "solver.max_step_attempts"},
    // Hinge spacing: b1 + b2 <= 0, directly or through Db.
    {"HingeSpacingSumNegative", R"({"model": {"plate": {"b1_m": 0.5, "b2_m": -0.5}}})",
     "model.plate.b2_m"},
    {"HingeSpacingSumZero", R"({"model": {"plate": {"b1_m": 0, "b2_m": 0}}})", "model.plate.b1_m"},
    {"HingeSpacingThroughDeltaB", R"({"model": {"delta_b_m": 1}})", "model.delta_b_m"},
    // Names.
    {"UnknownPreset", R"({"preset": "as_published"})", "preset"},
    {"UnknownTopLevelField", R"({"bogus": 1})", "bogus"},
    {"UnknownNestedField", R"({"model": {"link2": {"lenght_m": 1}}})", "model.link2.lenght_m"},
    {"WrongJsonType", R"({"model": {"stiffness_n_per_m": "stiff"}})", "model.stiffness_n_per_m"},
    {"FractionalUint", R"({"stop": {"semicycles": 1.5}})", "stop.semicycles"},
    {"NotJson", R"({"model": )", "json"},
    // Viscosity and damping factor are exclusive at one level.
    {"ViscosityAndDampingFactor",
     R"({"model": {"viscosity_n_s_per_m": 1e5, "damping_factor": 0.1}})", "model.damping_factor"},
    {"LinkViscosityAndDampingFactor",
     R"({"model": {"link1": {"viscosity_n_s_per_m": 1e5, "damping_factor": 0.1}}})",
     "model.link1.damping_factor"},
    // Uniform values are named as given, not as the member they resolve into.
    {"NegativeUniformStiffness", R"({"model": {"stiffness_n_per_m": -1}})",
     "model.stiffness_n_per_m"},
    {"NegativeDampingFactor", R"({"model": {"damping_factor": -0.1}})", "model.damping_factor"},
    {"NegativeFrictionTorque", R"({"model": {"hinge5": {"friction_torque_nm": -100}}})",
     "model.hinge5.friction_torque_nm"},
    {"ZeroGravity", R"({"model": {"gravity_m_s2": 0}})", "model.gravity_m_s2"},
    // The friction law (scenario.proto FrictionLaw): mu_s >= mu_d, v_t >= v_s.
    {"StaticRatioBelowOne", R"({"model": {"friction_law": {"static_ratio": 0.9}}})",
     "model.friction_law.static_ratio"},
    {"ZeroStictionVelocity", R"({"model": {"friction_law": {"stiction_velocity_rad_s": 0}}})",
     "model.friction_law.stiction_velocity_rad_s"},
    {"TransitionBelowStiction",
     R"({"model": {"friction_law": {"stiction_velocity_rad_s": 0.01,
       "transition_velocity_rad_s": 0.005}}})",
     "model.friction_law.transition_velocity_rad_s"},
    {"UnknownFrictionLaw", R"({"model": {"friction_law": {"kind": 7}}})",
     "model.friction_law.kind"},
    {"AtRestUnderThePapersLaw", R"({"stop": {"kind": "STOP_AT_REST"}})", "stop.kind"},
    // Unsigned and enum fields out of range.
    {"ZeroFrictionIterations", R"({"solver": {"friction_max_iterations": 0}})",
     "solver.friction_max_iterations"},
    {"TooManyFrictionIterations", R"({"solver": {"friction_max_iterations": 10001}})",
     "solver.friction_max_iterations"},
    {"NegativeUint", R"({"solver": {"friction_max_iterations": -1}})",
     "solver.friction_max_iterations"},
    {"TooManySemicycles", R"({"stop": {"kind": "STOP_SEMICYCLES", "semicycles": 1001}})",
     "stop.semicycles"},
    {"UnknownFrictionMethod", R"({"solver": {"friction_method": 7}})", "solver.friction_method"},
    {"UnknownEnumName", R"({"solver": {"integrator": "EULER"}})", "solver.integrator"},
    // Initial condition.
    {"RightAnglePhi1", R"({"initial": {"equilibrium": {"phi1_deg": 90}}})",
     "initial.equilibrium.phi1_deg"},
    {"ExplicitL1FarFromLength", R"({"initial": {"explicit_state": {"l1_m": 1.5}}})",
     "initial.explicit_state.l1_m"},
    {"StartShortBeyondTenPercent",
     R"({"preset": "paper_reproduction", "model": {"delta_l_m": 0.2}})", "model.delta_l_m"},
    {"ZeroFinalTime", R"({"stop": {"kind": "STOP_FINAL_TIME", "final_time_s": 0}})",
     "stop.final_time_s"},
    // A run "until t" without the t (it used to run 1 s silently).
    {"FinalTimeKindWithoutFinalTime", R"({"stop": {"kind": "STOP_FINAL_TIME"}})",
     "stop.final_time_s"},
    // Absurd magnitudes are refused at the field typed, not as the infinite
    // viscosity D = 0.1 would give with them.
    {"HugePlateMass", R"({"model": {"plate": {"mass_kg": 1e300}}})", "model.plate.mass_kg"},
    {"HugeStiffness", R"({"model": {"stiffness_n_per_m": 1e300}})", "model.stiffness_n_per_m"},
    {"UnknownStopKind", R"({"stop": {"kind": 9}})", "stop.kind"},
    // ... and so are derived ones (link 2's resolved length l2 + Dl; found by
    // scenario_binary_fuzzer: the resolved message did not resolve again).
    {"HugeDerivedLength", R"({"model": {"delta_l_m": 9e74}})", "model.delta_l_m"},
};

INSTANTIATE_TEST_SUITE_P(Cases, InvalidScenarioTest, ::testing::ValuesIn(kInvalidCases),
                         [](const ::testing::TestParamInfo<InvalidCase>& param) {
                           return param.param.name;
                         });

TEST(InvalidScenario, MessageNamesFieldAndRule) {
  Result<Scenario> s = ResolveScenario(Message(R"({"solver": {"step_s": 0}})"));
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.status().message(), "solver.step_s: " + s.status().rule());
  EXPECT_EQ(s.status().rule(), "must be in (0, 0.1]");
}

TEST(InvalidScenario, SolverRuleOnDerivedValueSaysWhatWasChecked) {
  // Db = 1 leaves b1 = 0: the user typed delta_b_m, the solver checked b1.
  Result<Scenario> s = ResolveScenario(Message(R"({"model": {"delta_b_m": 1}})"));
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.status().field(), "model.delta_b_m");
  EXPECT_NE(s.status().rule().find("model.plate.b1_m"), std::string::npos) << s.status().rule();
}

TEST(InvalidScenario, NanSetProgrammaticallyIsRejected) {
  v1::Scenario m;
  m.mutable_model()->mutable_link1()->set_inertia_kg_m2(std::numeric_limits<double>::quiet_NaN());
  EXPECT_EQ(RejectedField(m), "model.link1.inertia_kg_m2");
  m.Clear();
  m.mutable_initial()->mutable_explicit_state()->set_phi7_dot_rad_s(
      std::numeric_limits<double>::infinity());
  EXPECT_EQ(RejectedField(m), "initial.explicit_state.phi7_dot_rad_s");
}

// Field paths of every problem of a rejected scenario, in order.
std::vector<std::string> ProblemFields(const Status& status) {
  std::vector<std::string> fields;
  for (const FieldProblem& p : status.problems()) fields.push_back(p.field);
  return fields;
}

TEST(InvalidScenario, EveryProblemIsReported) {
  Result<Scenario> s = ResolveScenario(Message(R"({"preset": "printed",
      "model": {"plate": {"mass_kg": -1}, "link2": {"stiffness_n_per_m": 0}},
      "solver": {"step_s": 0.5}})"));
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(ProblemFields(s.status()),
            (std::vector<std::string>{"preset", "model.plate.mass_kg",
                                      "model.link2.stiffness_n_per_m", "solver.step_s"}));
  EXPECT_NE(s.status().message().find("(and 3 more)"), std::string::npos) << s.status().message();
}

TEST(InvalidScenario, EveryProblemOfTheResolvedValuesIsReported) {
  // Each passes its own range; the solver's cross-field rules fail for all three.
  Result<Scenario> s = ResolveScenario(Message(R"({"model": {"delta_b_m": 1,
      "link1": {"com_distance_m": 2}, "link3": {"com_distance_m": 3}}})"));
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(ProblemFields(s.status()),
            (std::vector<std::string>{"model.link1.com_distance_m", "model.link3.com_distance_m",
                                      "model.delta_b_m"}));
}

TEST(InvalidScenario, ProblemsAreCapped) {
  // 3 links x 6 fields + 6 hinges x 2 fields = 30 bad values.
  std::string json = R"({"model": {)";
  for (int k = 1; k <= 3; ++k) {
    json +=
        "\"link" + std::to_string(k) + R"(": {"mass_kg": -1, "inertia_kg_m2": -1, )" +
        R"("length_m": -1, "com_distance_m": -1, "stiffness_n_per_m": -1, "damping_factor": -1}, )";
  }
  for (int j = 1; j <= 6; ++j) {
    json += "\"hinge" + std::to_string(j) +
            R"(": {"friction_radius_m": -1, "friction_torque_nm": -1})" + (j < 6 ? ", " : "");
  }
  json += "}}";
  Result<Scenario> s = ResolveScenario(Message(json));
  ASSERT_FALSE(s.ok());
  const auto& problems = s.status().problems();
  ASSERT_EQ(problems.size(), ProblemList::kMaxProblems + 1);
  EXPECT_EQ(problems.back().field, "");
  EXPECT_NE(problems.back().rule.find("10 more problems not listed"), std::string::npos)
      << problems.back().rule;
}

TEST(InvalidScenario, AnUnknownPresetIsQuotedBounded) {
  v1::Scenario m;
  m.set_preset(std::string(100000, 'p'));
  Result<Scenario> s = ResolveScenario(m);
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.status().field(), "preset");
  EXPECT_LT(s.status().message().size(), 300u) << s.status().message();
  EXPECT_NE(s.status().message().find("(100000 bytes)"), std::string::npos);
}

TEST(ValidScenario, OverridesAcrossLevelsAreNotConflicts) {
  // A member's own viscosity overrides the model's damping factor (and vice versa).
  EXPECT_TRUE(
      ResolveScenario(
          Message(R"({"model": {"damping_factor": 0.2, "link2": {"viscosity_n_s_per_m": 5e4}}})"))
          .ok());
  EXPECT_TRUE(
      ResolveScenario(
          Message(R"({"model": {"viscosity_n_s_per_m": 5e4, "link3": {"damping_factor": 0.3}}})"))
          .ok());
  EXPECT_TRUE(ResolveScenario(v1::Scenario()).ok());
  EXPECT_TRUE(ResolveScenario(Message(R"({"preset": "paper_reproduction"})")).ok());
  // camelCase JSON names are accepted too (proto3 JSON mapping).
  EXPECT_TRUE(ResolveScenario(Message(R"({"model": {"stiffnessNPerM": 1e8}})")).ok());
}

}  // namespace
}  // namespace swingplate::convert
