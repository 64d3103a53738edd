// ToMessage(Summary): every field filled, radians -> `_deg`, channel names from
// the solver's channel table, statuses mapped one to one.
#include <gtest/gtest.h>

#include <cmath>

#include "convert/scenario_conversion.h"

namespace swingplate::convert {
namespace {

constexpr double kDegreesPerRadian = 180.0 / 3.14159265358979323846;

Summary KnownSummary() {
  Summary s;
  s.status = RunStatus::kOk;
  s.message = "fine";
  s.failure_time = 0.0;
  s.initial.equilibrium_position = Vector3(-0.5235987755982988, 1.0000128, -1.1e-5);
  s.initial.position = Vector3(-0.5235987755982988, 1.0000028, -1.1e-5);
  s.initial.velocity = Vector3(0.1, 0.2, 0.3);
  s.initial.holding_force = -17033.6;
  s.initial.equilibrium_residual = 2.9e-7;
  s.initial.iterations = 3;
  s.semicycle_complete = true;
  s.tau = 1.0159678;
  s.tau_last_step = 1.015;
  s.phi1_tau = 0.4088;
  s.phi1_last_step = 0.4087;
  s.delta_phi1 = 21.9178;
  s.max_phi1_dot = 1.4484;
  s.semicycle_end_times = {1.0159678, 2.04};
  s.semicycle_end_phi1 = {0.4088, -0.3};
  s.semicycles = {{1.0159678, 0.4088, 602.8, 0.03}, {2.04, -0.3, 552.1, 0.001}};
  s.semicycle_count = 2;
  s.rest = {true, 13.1, -0.013, 385.3, 720.0, 334.7, 6.7e-5};
  for (int c = kForceChannelFirst; c <= kForceChannelLast; ++c) {
    ForceStatistics& f = s.forces[static_cast<size_t>(c - kForceChannelFirst)];
    f.min = -c;
    f.max = 10.0 * c;
    f.end = 0.5 * c;
    f.time_of_min = 0.001 * c;
    f.time_of_max = 0.002 * c;
  }
  for (size_t k = 0; k < 3; ++k) {
    MemberForceAnalysis& m = s.members[k];
    m.has_smooth_rise = k != 2;
    m.oscillation_end_time = 0.08 + static_cast<double>(k);
    m.oscillation_end_phi1 = -0.51 + 0.01 * static_cast<double>(k);
    m.oscillation_end_value = 23749.06 + static_cast<double>(k);
    m.maximum = 30184.2 + static_cast<double>(k);
    m.maximum_phi1 = 0.1 * static_cast<double>(k);
    m.end_value = 29999.44;
    m.max_mean = 30188.15;
    m.amplitude_at_max_mean = 162.22;
    m.end_mean = 29999.76;
    m.end_amplitude = 36.58;
    m.local_extrema = 14 + static_cast<int>(k);
  }
  s.stats.steps = 1016;
  s.stats.rejected_steps = 2;
  s.stats.switch_steps = 3;
  s.stats.evaluations = 4065;
  s.stats.friction_iterations = 14201;
  s.stats.max_friction_iterations = 5;
  s.stats.wall_seconds = 0.0064;
  s.stats.final_time = 1.016;
  s.stats.energy_balance_error = 8.5e-5;
  return s;
}

TEST(SummaryConversion, AnglesBecomeDegrees) {
  const v1::Summary m = ToMessage(KnownSummary());
  EXPECT_NEAR(m.phi1_tau_deg(), 0.4088 * kDegreesPerRadian, 1e-12);
  EXPECT_NEAR(m.phi1_tau_deg(), 23.4225, 1e-4);  // by hand: 0.4088 rad
  EXPECT_NEAR(m.phi1_last_step_deg(), 0.4087 * kDegreesPerRadian, 1e-12);
  ASSERT_EQ(m.semicycle_end_phi1_deg_size(), 2);
  EXPECT_NEAR(m.semicycle_end_phi1_deg(1), -0.3 * kDegreesPerRadian, 1e-12);
  EXPECT_NEAR(m.initial().phi1_deg(), -30.0, 1e-12);
  EXPECT_NEAR(m.initial().phi7_deg(), -1.1e-5 * kDegreesPerRadian, 1e-15);
  EXPECT_NEAR(m.initial().phi7_equilibrium_deg(), -1.1e-5 * kDegreesPerRadian, 1e-15);
  EXPECT_NEAR(m.members(0).oscillation_end_phi1_deg(), -0.51 * kDegreesPerRadian, 1e-12);
  EXPECT_NEAR(m.members(2).maximum_phi1_deg(), 0.2 * kDegreesPerRadian, 1e-12);
  ASSERT_EQ(m.semicycles_size(), 2);
  EXPECT_NEAR(m.semicycles(1).end_phi1_deg(), -0.3 * kDegreesPerRadian, 1e-12);
  EXPECT_NEAR(m.rest().phi1_deg(), -0.013 * kDegreesPerRadian, 1e-12);
  // Angular rates stay rad/s.
  EXPECT_EQ(m.max_phi1_dot_rad_s(), 1.4484);
  EXPECT_EQ(m.initial().phi1_dot_rad_s(), 0.1);
}

TEST(SummaryConversion, EveryOtherFieldIsCopied) {
  const v1::Summary m = ToMessage(KnownSummary());
  EXPECT_EQ(m.status(), v1::RUN_STATUS_OK);
  EXPECT_EQ(m.message(), "fine");
  EXPECT_TRUE(m.semicycle_complete());
  EXPECT_EQ(m.tau_s(), 1.0159678);
  EXPECT_EQ(m.tau_last_step_s(), 1.015);
  EXPECT_EQ(m.delta_phi1_percent(), 21.9178);
  ASSERT_EQ(m.semicycle_end_times_s_size(), 2);
  EXPECT_EQ(m.semicycle_end_times_s(1), 2.04);
  EXPECT_EQ(m.initial().l1_equilibrium_m(), 1.0000128);
  EXPECT_EQ(m.initial().l1_m(), 1.0000028);
  EXPECT_EQ(m.initial().l1_dot_m_s(), 0.2);
  EXPECT_EQ(m.initial().phi7_dot_rad_s(), 0.3);
  EXPECT_EQ(m.initial().holding_force_n(), -17033.6);
  EXPECT_EQ(m.initial().equilibrium_residual(), 2.9e-7);
  EXPECT_EQ(m.initial().iterations(), 3u);

  ASSERT_EQ(m.forces_size(), kForceChannelLast - kForceChannelFirst + 1);
  const char* names[] = {"N1", "N2", "N3", "N4", "N5", "N6", "T1", "T2", "T3",
                         "T4", "T5", "T6", "M1", "M2", "M3", "M4", "M5", "M6"};
  for (int i = 0; i < m.forces_size(); ++i) {
    const int c = kForceChannelFirst + i;
    const v1::ForceStatistics& f = m.forces(i);
    EXPECT_EQ(f.channel(), names[i]);
    EXPECT_EQ(f.channel(), GetChannelInfo(c).name);
    EXPECT_EQ(f.min(), -c);
    EXPECT_EQ(f.max(), 10.0 * c);
    EXPECT_EQ(f.end(), 0.5 * c);
    EXPECT_EQ(f.time_of_min_s(), 0.001 * c);
    EXPECT_EQ(f.time_of_max_s(), 0.002 * c);
  }
  ASSERT_EQ(m.members_size(), 3);
  const char* members[] = {"N2", "N4", "N6"};
  for (int k = 0; k < 3; ++k) {
    const v1::MemberForceAnalysis& a = m.members(k);
    EXPECT_EQ(a.channel(), members[k]);
    EXPECT_EQ(a.has_smooth_rise(), k != 2);
    EXPECT_EQ(a.oscillation_end_time_s(), 0.08 + k);
    EXPECT_EQ(a.oscillation_end_value_n(), 23749.06 + k);
    EXPECT_EQ(a.maximum_n(), 30184.2 + k);
    EXPECT_EQ(a.end_value_n(), 29999.44);
    EXPECT_EQ(a.max_mean_n(), 30188.15);
    EXPECT_EQ(a.amplitude_at_max_mean_n(), 162.22);
    EXPECT_EQ(a.end_mean_n(), 29999.76);
    EXPECT_EQ(a.end_amplitude_n(), 36.58);
    EXPECT_EQ(a.local_extrema(), static_cast<uint32_t>(14 + k));
  }
  EXPECT_EQ(m.semicycles(0).end_time_s(), 1.0159678);
  EXPECT_EQ(m.semicycles(0).friction_work_j(), 602.8);
  EXPECT_EQ(m.semicycles(1).damping_work_j(), 0.001);
  EXPECT_EQ(m.semicycle_count(), 2u);
  EXPECT_TRUE(m.rest().at_rest());
  EXPECT_EQ(m.rest().time_s(), 13.1);
  EXPECT_EQ(m.rest().driving_torque_nm(), 385.3);
  EXPECT_EQ(m.rest().static_capacity_nm(), 720.0);
  EXPECT_EQ(m.rest().holding_margin_nm(), 334.7);
  EXPECT_EQ(m.rest().absorbed_energy_j(), 6.7e-5);
  EXPECT_EQ(m.stats().steps(), 1016u);
  EXPECT_EQ(m.stats().rejected_steps(), 2u);
  EXPECT_EQ(m.stats().switch_steps(), 3u);
  EXPECT_EQ(m.stats().evaluations(), 4065u);
  EXPECT_EQ(m.stats().friction_iterations(), 14201u);
  EXPECT_EQ(m.stats().max_friction_iterations(), 5u);
  EXPECT_EQ(m.stats().wall_seconds(), 0.0064);
  EXPECT_EQ(m.stats().final_time_s(), 1.016);
  EXPECT_EQ(m.stats().energy_balance_error_j(), 8.5e-5);
}

TEST(SummaryConversion, StatusesMapOneToOne) {
  const std::pair<RunStatus, v1::RunStatus> map[] = {
      {RunStatus::kOk, v1::RUN_STATUS_OK},
      {RunStatus::kFrictionLocking, v1::RUN_STATUS_FRICTION_LOCKING},
      {RunStatus::kNonConvergence, v1::RUN_STATUS_NON_CONVERGENCE},
      {RunStatus::kInvalid, v1::RUN_STATUS_INVALID},
      {RunStatus::kCancelled, v1::RUN_STATUS_CANCELLED},
      {RunStatus::kTimeLimit, v1::RUN_STATUS_TIME_LIMIT},
      {RunStatus::kStepLimit, v1::RUN_STATUS_STEP_LIMIT},
  };
  for (const auto& [solver, api] : map) {
    Summary s;
    s.status = solver;
    s.failure_time = 0.25;
    const v1::Summary m = ToMessage(s);
    EXPECT_EQ(m.status(), api) << RunStatusName(solver);
    EXPECT_EQ(m.failure_time_s(), 0.25);
  }
}

TEST(SummaryConversion, JsonUsesProtoFieldNamesAndPrintsZeros) {
  Summary s;
  s.status = RunStatus::kTimeLimit;
  const std::string json = ToJson(ToMessage(s), false);
  EXPECT_NE(json.find("\"status\":\"RUN_STATUS_TIME_LIMIT\""), std::string::npos) << json;
  EXPECT_NE(json.find("\"tau_s\":0"), std::string::npos) << json;         // zero printed
  EXPECT_NE(json.find("\"phi1_tau_deg\":0"), std::string::npos) << json;  // snake_case
  EXPECT_EQ(json.find('\n'), std::string::npos);                          // compact
  EXPECT_NE(ToJson(ToMessage(s), true).find('\n'), std::string::npos);    // pretty
}

}  // namespace
}  // namespace swingplate::convert
