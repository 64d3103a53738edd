// Presets and the resolution order of scenario_conversion.h: documented
// defaults, D -> beta per member, design variants, the paper_reproduction
// start (L1 = L1_eq - Dl), degrees -> radians and the solver options.
#include <gtest/gtest.h>

#include <cmath>

#include "convert/field_paths.h"
#include "convert/scenario_conversion.h"
#include "scenario_test_support.h"

namespace swingplate::convert {
namespace {

using testing::Message;
using testing::Resolve;

constexpr double kPi = 3.14159265358979323846;

// beta = 2 D sqrt(3 c m4) / 3, written out here rather than calling the solver.
double Beta(double d, double c, double m4) { return 2.0 * d * std::sqrt(3.0 * c * m4) / 3.0; }

TEST(Presets, AsPrintedIsTheDefaultWithThePrintedValues) {
  const Scenario s = Resolve("{}");
  const Parameters& p = s.parameters;
  for (const LinkParameters& l : p.links) {
    EXPECT_EQ(l.mass, 5.0);
    EXPECT_EQ(l.inertia, 0.4167);
    EXPECT_EQ(l.com_distance, 0.5);
    EXPECT_EQ(l.stiffness, 5e8);
    // D = 0.1 with c = 5e8 N/m and m4 = 3000 kg: 141421.356... N s/m.
    EXPECT_NEAR(l.viscosity, 141421.35623730952, 1e-9);
  }
  EXPECT_EQ(p.links[0].length, 1.0);
  EXPECT_EQ(p.links[1].length, 1.0);
  EXPECT_EQ(p.plate_mass, 3000.0);
  EXPECT_EQ(p.plate_inertia, 1250.0);
  EXPECT_EQ(p.b1, 1.0);
  EXPECT_EQ(p.b2, 1.0);
  EXPECT_EQ(p.b3, 1.0);
  EXPECT_EQ(p.b4, 0.5);
  EXPECT_EQ(p.gravity, 9.81);
  for (const HingeParameters& h : p.hinges) {
    EXPECT_EQ(h.friction_radius, 0.025);
    EXPECT_EQ(h.friction_torque, 0.0);
  }
  EXPECT_NEAR(p.EquivalentInertia(), 3005.0001, 1e-9);  // 3 (0.4167 + 5 * 0.25) + 3000
  EXPECT_EQ(s.initial.kind, InitialCondition::Kind::kEquilibrium);
  EXPECT_NEAR(s.initial.phi1_0, -30.0 * kPi / 180.0, 1e-15);
  EXPECT_EQ(s.initial.l1_offset, 0.0);
  EXPECT_EQ(s.initial.phi7_offset, 0.0);
  // The explicit name means the same as the empty one.
  testing::ExpectSameScenario(s, Resolve(R"({"preset": "as_printed"})"));
}

TEST(Presets, PaperReproductionUsesTheStatedEquivalentInertia) {
  const Scenario s = Resolve(R"({"preset": "paper_reproduction"})");
  // Exactly the decimal 0.714 (provenance logs print the preset value as given).
  for (const LinkParameters& l : s.parameters.links) EXPECT_EQ(l.inertia, 0.714);
  EXPECT_NEAR(s.parameters.EquivalentInertia(), 3005.892, 1e-9);
  // Everything else equals the printed values.
  Scenario printed = Resolve("{}");
  for (LinkParameters& l : printed.parameters.links) l.inertia = s.parameters.links[0].inertia;
  testing::ExpectSameScenario(s, printed);
}

TEST(Presets, PaperReproductionStartsTheSpringsDeltaLShort) {
  EXPECT_EQ(Resolve(R"({"preset": "paper_reproduction", "model": {"delta_l_m": 1e-4}})")
                .initial.l1_offset,
            -1e-4);
  EXPECT_EQ(Resolve(R"({"preset": "paper_reproduction", "model": {"delta_l_m": -1e-4}})")
                .initial.l1_offset,
            1e-4);
  // An explicit offset adds to the shift.
  EXPECT_DOUBLE_EQ(Resolve(R"({"preset": "paper_reproduction", "model": {"delta_l_m": 1e-4},
                              "initial": {"equilibrium": {"l1_offset_m": 3e-5}}})")
                       .initial.l1_offset,
                   3e-5 - 1e-4);
  // Switched off explicitly: the true equilibrium.
  EXPECT_EQ(Resolve(R"({"preset": "paper_reproduction", "model": {"delta_l_m": 1e-4},
                        "initial": {"equilibrium": {"start_short_by_delta_l": false}}})")
                .initial.l1_offset,
            0.0);
  // As printed: no shift unless asked for.
  EXPECT_EQ(Resolve(R"({"model": {"delta_l_m": 1e-4}})").initial.l1_offset, 0.0);
  EXPECT_EQ(
      Resolve(
          R"({"model": {"delta_l_m": 1e-4}, "initial": {"equilibrium": {"start_short_by_delta_l": true}}})")
          .initial.l1_offset,
      -1e-4);
  // An explicit state is taken as given.
  const Scenario e = Resolve(R"({"preset": "paper_reproduction", "model": {"delta_l_m": 1e-4},
                                 "initial": {"explicit_state": {"phi1_dot_rad_s": 0.5}}})");
  EXPECT_EQ(e.initial.kind, InitialCondition::Kind::kExplicit);
  EXPECT_EQ(e.initial.position[1], 1.0);  // default L1 = l1
  EXPECT_NEAR(e.initial.position[0], -30.0 * kPi / 180.0, 1e-15);
  EXPECT_EQ(e.initial.velocity[0], 0.5);
}

TEST(DampingFactor, ConvertedWithEachMembersOwnStiffnessAndThePlateMass) {
  const Scenario s = Resolve(R"({"model": {
      "stiffness_n_per_m": 2e8, "damping_factor": 0.3, "plate": {"mass_kg": 2500},
      "link1": {"viscosity_n_s_per_m": 1000},
      "link2": {"stiffness_n_per_m": 1e8},
      "link3": {"damping_factor": 0.05}}})");
  // By hand: 2 * 0.3 * sqrt(3 * 1e8 * 2500) / 3 = 173205.0807568877 N s/m.
  EXPECT_NEAR(s.parameters.links[1].viscosity, 173205.0807568877, 1e-8);
  EXPECT_NEAR(s.parameters.links[1].viscosity, Beta(0.3, 1e8, 2500), 1e-8);
  // 2 * 0.05 * sqrt(3 * 2e8 * 2500) / 3 = 40824.8290463863 N s/m.
  EXPECT_NEAR(s.parameters.links[2].viscosity, 40824.8290463863, 1e-8);
  EXPECT_EQ(s.parameters.links[0].viscosity, 1000.0);
  EXPECT_EQ(s.parameters.links[0].stiffness, 2e8);
  EXPECT_EQ(s.parameters.links[1].stiffness, 1e8);
}

TEST(DampingFactor, DefaultDStaysWhenTheStiffnessChanges) {
  // D = 0.1 is the default, so a softer member gets a smaller beta.
  const Scenario s = Resolve(R"({"model": {"stiffness_n_per_m": 1e8}})");
  for (const LinkParameters& l : s.parameters.links)
    EXPECT_NEAR(l.viscosity, 63245.55320336759, 1e-8);
  Result<double> d = GetScenarioNumber(v1::Scenario(), "model.damping_factor");
  ASSERT_TRUE(d.ok());
  EXPECT_NEAR(*d, 0.1, 1e-15);
  // A uniform viscosity is used as given.
  const Scenario v =
      Resolve(R"({"model": {"stiffness_n_per_m": 1e8, "viscosity_n_s_per_m": 12345}})");
  for (const LinkParameters& l : v.parameters.links) EXPECT_EQ(l.viscosity, 12345.0);
}

TEST(DesignVariant, AppliedAfterTheOverrides) {
  const Scenario s = Resolve(R"({"model": {"delta_l_m": 1e-4, "delta_b_m": 0.5}})");
  EXPECT_DOUBLE_EQ(s.parameters.links[1].length, 1.0001);
  EXPECT_EQ(s.parameters.links[0].length, 1.0);
  EXPECT_EQ(s.parameters.links[2].length, 1.0);
  EXPECT_EQ(s.parameters.b1, 0.5);
  EXPECT_EQ(s.parameters.b2, 1.5);
  const Scenario o = Resolve(
      R"({"model": {"delta_l_m": 1e-4, "link2": {"length_m": 1.2}, "plate": {"b1_m": 2}}})");
  EXPECT_DOUBLE_EQ(o.parameters.links[1].length, 1.2001);
  EXPECT_EQ(o.parameters.b1, 2.0);
}

TEST(Overrides, HingeAndPlateValuesWinOverUniformOnes) {
  const Scenario s = Resolve(
      R"({"model": {"friction_radius_m": 0.05, "friction_torque_nm": 100, "gravity_m_s2": 9.80665,
      "hinge4": {"friction_radius_m": 0.01}, "hinge6": {"friction_torque_nm": 20},
      "plate": {"inertia_kg_m2": 1000, "b3_m": 0.8, "b4_m": -0.2},
      "link3": {"mass_kg": 7, "inertia_kg_m2": 0.5, "com_distance_m": 0.4}}})");
  for (size_t j = 0; j < 6; ++j) {
    EXPECT_EQ(s.parameters.hinges[j].friction_radius, j == 3 ? 0.01 : 0.05) << j;
    EXPECT_EQ(s.parameters.hinges[j].friction_torque, j == 5 ? 20.0 : 100.0) << j;
  }
  EXPECT_EQ(s.parameters.gravity, 9.80665);
  EXPECT_EQ(s.parameters.plate_inertia, 1000.0);
  EXPECT_EQ(s.parameters.b3, 0.8);
  EXPECT_EQ(s.parameters.b4, -0.2);
  EXPECT_EQ(s.parameters.links[2].mass, 7.0);
  EXPECT_EQ(s.parameters.links[2].inertia, 0.5);
  EXPECT_EQ(s.parameters.links[2].com_distance, 0.4);
  EXPECT_EQ(s.parameters.links[0].mass, 5.0);
}

TEST(InitialCondition, DegreesBecomeRadians) {
  const Scenario s = Resolve(
      R"({"initial": {"equilibrium": {"phi1_deg": 25, "phi7_offset_deg": 0.5, "l1_offset_m": 1e-5}}})");
  EXPECT_NEAR(s.initial.phi1_0, 25.0 * kPi / 180.0, 1e-15);
  EXPECT_NEAR(s.initial.phi7_offset, 0.5 * kPi / 180.0, 1e-17);
  EXPECT_EQ(s.initial.l1_offset, 1e-5);
  const Scenario e =
      Resolve(R"({"initial": {"explicit_state": {"phi1_deg": -20, "l1_m": 1.001, "phi7_deg": 2,
      "phi1_dot_rad_s": 0.1, "l1_dot_m_s": -0.01, "phi7_dot_rad_s": 0.02}}})");
  EXPECT_EQ(e.initial.kind, InitialCondition::Kind::kExplicit);
  EXPECT_NEAR(e.initial.position[0], -20.0 * kPi / 180.0, 1e-15);
  EXPECT_EQ(e.initial.position[1], 1.001);
  EXPECT_NEAR(e.initial.position[2], 2.0 * kPi / 180.0, 1e-16);
  EXPECT_EQ(e.initial.velocity, Vector3(0.1, -0.01, 0.02));
  const Scenario pushed =
      Resolve(R"({"initial": {"equilibrium": {"phi1_dot_rad_s": 0.3, "l1_dot_m_s": 1e-4,
      "phi7_dot_rad_s": -0.01}}})");
  EXPECT_EQ(pushed.initial.kind, InitialCondition::Kind::kEquilibrium);
  EXPECT_EQ(pushed.initial.velocity, Vector3(0.3, 1e-4, -0.01));
  EXPECT_EQ(Resolve("{}").initial.velocity, Vector3::Zero());
}

TEST(SolverOptions, DefaultsAndEnums) {
  const Scenario d = Resolve("{}");
  EXPECT_EQ(d.solver.friction_method, FrictionMethod::kFixedPoint);
  EXPECT_EQ(d.solver.formulation, DynamicsFormulation::kLagrange);
  EXPECT_EQ(d.solver.integrator, IntegratorKind::kRungeKutta4);
  EXPECT_EQ(d.solver.friction_tolerance, 1e-9);
  EXPECT_EQ(d.solver.friction_max_iterations, 100);
  EXPECT_EQ(d.solver.step, 1e-3);
  EXPECT_EQ(d.solver.relative_tolerance, 1e-8);
  EXPECT_EQ(d.solver.absolute_tolerance, 1e-10);
  EXPECT_EQ(d.solver.max_step, 1e-3);
  EXPECT_EQ(d.solver.max_step_attempts, 100'000'000u);
  EXPECT_EQ(d.stop.kind, StopCondition::Kind::kFirstSemicycle);
  EXPECT_EQ(d.stop.semicycles, 1);
  EXPECT_EQ(d.stop.max_time, 20.0);

  const Scenario s = Resolve(R"({"solver": {"friction_method": "FRICTION_METHOD_NEWTON",
      "integrator": "INTEGRATOR_DORMAND_PRINCE_45", "formulation": "FORMULATION_NEWTON_EULER",
      "friction_tolerance_nm": 1e-11, "friction_max_iterations": 40, "step_s": 5e-4,
      "relative_tolerance": 1e-9, "absolute_tolerance": 1e-12, "max_step_s": 2e-3,
      "max_step_attempts": "123456789012345"},
      "stop": {"kind": "STOP_SEMICYCLES", "semicycles": 3, "max_time_s": 5}})");
  EXPECT_EQ(s.solver.friction_method, FrictionMethod::kNewton);
  EXPECT_EQ(s.solver.integrator, IntegratorKind::kDormandPrince45);
  EXPECT_EQ(s.solver.formulation, DynamicsFormulation::kNewtonEuler);
  EXPECT_EQ(s.solver.friction_tolerance, 1e-11);
  EXPECT_EQ(s.solver.friction_max_iterations, 40);
  EXPECT_EQ(s.solver.step, 5e-4);
  EXPECT_EQ(s.solver.relative_tolerance, 1e-9);
  EXPECT_EQ(s.solver.absolute_tolerance, 1e-12);
  EXPECT_EQ(s.solver.max_step, 2e-3);
  EXPECT_EQ(s.solver.max_step_attempts, 123'456'789'012'345u);
  EXPECT_EQ(s.stop.kind, StopCondition::Kind::kSemicycles);
  EXPECT_EQ(s.stop.semicycles, 3);
  EXPECT_EQ(s.stop.max_time, 5.0);

  const Scenario t = Resolve(R"({"stop": {"kind": "STOP_FINAL_TIME", "final_time_s": 0.25}})");
  EXPECT_EQ(t.stop.kind, StopCondition::Kind::kFinalTime);
  EXPECT_EQ(t.stop.final_time, 0.25);
}

}  // namespace
}  // namespace swingplate::convert
