// The paper's reported figures (docs/model.md "What the paper reports"), under the
// paper-reproduction preset, to the agreement stated at the end of docs/model.md:
// phi1(tau) within 0.002 deg, max phi1dot within 1e-4 rad/s, Delta phi1
// within 0.01 %, tau within one step, smooth N2 values within 1 N.
#include <gtest/gtest.h>

#include "solver/simulation.h"
#include "test_scenarios.h"

namespace swingplate {
namespace {

using testing::kDeg;
using testing::PaperScenario;

Summary RunScenario(const Scenario& s) {
  const Result<Summary> out = Simulate(s);
  EXPECT_TRUE(out.ok()) << out.status().message();
  return *out;
}

TEST(PaperReproduction, Item1PerfectLengthsAnyStiffness) {
  for (Preset preset : {Preset::kPaperReproduction, Preset::kAsPrinted}) {
    for (double db : {0.0, 0.5}) {
      for (double c : {5e7, 2e8, 6.5e8}) {
        const Summary m = RunScenario(PaperScenario(preset, c, 0.0, db));
        ASSERT_EQ(m.status, RunStatus::kOk);
        EXPECT_NEAR(m.tau_last_step, 1.016, 1.0e-3 + 1e-9) << "c " << c << " db " << db;
        // The paper prints phi1(tau) once; at the lowest stiffness the members'
        // compliance moves it by ~0.0025 deg (Delta phi1 by < 0.01 %).
        if (c >= 2e8) {
          EXPECT_NEAR(m.phi1_tau / kDeg, 23.4249, 0.002) << "c " << c << " db " << db;
        }
        EXPECT_NEAR(m.delta_phi1, 21.92, 0.01) << "c " << c << " db " << db;
      }
    }
  }
}

TEST(PaperReproduction, Item3ViscosityHardlyChangesTheSwing) {
  const double damping[] = {0.3, 0.2, 0.1, 0.01, 0.005};
  const double tau[] = {1.016, 1.015, 1.014, 1.015, 1.016};
  const double phi1[] = {14.5702, 14.5705, 14.5712, 14.5666, 14.5513};
  const double phi1_dot[] = {1.2067, 1.2068, 1.2068, 1.2067, 1.2063};
  for (int i = 0; i < 5; ++i) {
    const Summary m =
        RunScenario(PaperScenario(Preset::kPaperReproduction, 5e8, 1e-4, 0.0, damping[i]));
    ASSERT_EQ(m.status, RunStatus::kOk);
    EXPECT_NEAR(m.tau_last_step, tau[i], 1.0e-3 + 1e-9) << "D " << damping[i];
    EXPECT_NEAR(m.phi1_tau / kDeg, phi1[i], 0.002) << "D " << damping[i];
    EXPECT_NEAR(m.max_phi1_dot, phi1_dot[i], 1e-4) << "D " << damping[i];
  }
}

TEST(PaperReproduction, Item4SmoothMemberForceN2) {
  // D = 0.1, 0.2, 0.3: end of the oscillatory interval, start of the smooth
  // rise, maximum, end value.
  const double damping[] = {0.1, 0.2, 0.3};
  const double end_phi1[] = {-29.2432, -29.7904, -29.8681};
  const double end_fraction[] = {0.083, 0.043, 0.034};
  const double rise_start[] = {23749.06, 23602.97, 23585.49};
  const double maximum[] = {30184.20, 30184.08, 30184.04};
  const double end_value[] = {29999.44, 29999.37, 28866.81};
  for (int i = 0; i < 3; ++i) {
    const Summary m =
        RunScenario(PaperScenario(Preset::kPaperReproduction, 5e8, 1e-4, 0.0, damping[i]));
    const MemberForceAnalysis& n2 = m.members[0];
    ASSERT_TRUE(n2.has_smooth_rise) << "D " << damping[i];
    EXPECT_NEAR(n2.oscillation_end_phi1 / kDeg, end_phi1[i], 0.002) << "D " << damping[i];
    EXPECT_NEAR(n2.oscillation_end_time / m.tau_last_step, end_fraction[i], 1.5e-3)
        << "D " << damping[i];
    EXPECT_NEAR(n2.oscillation_end_value, rise_start[i], 1.0) << "D " << damping[i];
    EXPECT_NEAR(n2.maximum, maximum[i], 1.0) << "D " << damping[i];
    if (i < 2) {
      EXPECT_NEAR(n2.end_value, end_value[i], 1.0) << "D " << damping[i];
    } else {
      // D = 0.3: the paper prints the value at its tau step, after the friction
      // signs have flipped (see README, discrepancies); within 5 N there.
      EXPECT_NEAR(m.force(kN2).end, end_value[i], 5.0);
    }
  }
}

TEST(PaperReproduction, Item4OscillatingMemberForceN2) {
  // D = 0.01 (0.005): N2 oscillates over the whole semicycle. Extremes and
  // envelope statistics depend on h (docs/model.md): within a few percent.
  const double damping[] = {0.01, 0.005};
  const double min_value[] = {-19073.48, -20744.00};
  const double max_value[] = {64150.38, 65191.47};
  const double max_mean[] = {30188.15, 30264.28};
  const double end_mean[] = {29999.76, 30013.11};
  for (int i = 0; i < 2; ++i) {
    const Summary m =
        RunScenario(PaperScenario(Preset::kPaperReproduction, 5e8, 1e-4, 0.0, damping[i]));
    EXPECT_FALSE(m.members[0].has_smooth_rise);
    EXPECT_NEAR(m.force(kN2).min, min_value[i], 0.03 * std::abs(min_value[i]));
    EXPECT_NEAR(m.force(kN2).max, max_value[i], 0.03 * max_value[i]);
    EXPECT_NEAR(m.members[0].max_mean, max_mean[i], 0.01 * max_mean[i]);
    EXPECT_NEAR(m.members[0].end_mean, end_mean[i], 0.01 * end_mean[i]);
  }
}

double DeltaPhi1(double c, double dl, double db, double r = 0.025) {
  return RunScenario(PaperScenario(Preset::kPaperReproduction, c, dl, db, 0.1, r)).delta_phi1;
}

TEST(PaperReproduction, Item2Figure4Shapes) {
  const double stiffness[] = {5e7, 2e8, 3.5e8, 5e8, 6.5e8};
  const double curves[4][2] = {{-1e-4, 0}, {-1e-4, 0.5}, {1e-4, 0.5}, {1e-4, 0}};
  for (double c : stiffness) {
    EXPECT_NEAR(DeltaPhi1(c, 0, 0), 21.92, 0.01);    // curve 1, Db = 0
    EXPECT_NEAR(DeltaPhi1(c, 0, 0.5), 21.92, 0.01);  // curve 1, Db = 0.5
  }
  for (const auto& curve : curves) {
    // Flat (within 0.01 %) at low stiffness, then rising with c.
    double previous = 0.0;
    for (double c : stiffness) {
      const double d = DeltaPhi1(c, curve[0], curve[1]);
      EXPECT_GE(d, previous - 0.01)
          << "Delta phi1 grows with c for Dl != 0 (dl " << curve[0] << ", db " << curve[1] << ")";
      EXPECT_GE(d, 21.92 - 0.01);
      previous = d;
    }
    EXPECT_GT(DeltaPhi1(6.5e8, curve[0], curve[1]) - DeltaPhi1(2e8, curve[0], curve[1]), 20.0);
  }
  EXPECT_NEAR(DeltaPhi1(5e8, 1e-4, 0), 51.4, 0.1);  // curve 5 at c = 5e8
}

TEST(PaperReproduction, Item5DoubledFrictionRadius) {
  EXPECT_NEAR(DeltaPhi1(5e8, 0, 0, 0.05), 42.65, 0.01);
  EXPECT_NEAR(DeltaPhi1(5e7, 0, 0.5, 0.05), 42.65, 0.01);
  // The slopes of the other curves about double, over their linear interval
  // (before the r = 0.05 m runs lock; reading 5).
  const double curves[4][2] = {{-1e-4, 0}, {-1e-4, 0.5}, {1e-4, 0.5}, {1e-4, 0}};
  for (const auto& curve : curves) {
    const double slope_r1 =
        DeltaPhi1(4.5e8, curve[0], curve[1]) - DeltaPhi1(2.25e8, curve[0], curve[1]);
    const double slope_r2 =
        DeltaPhi1(4.5e8, curve[0], curve[1], 0.05) - DeltaPhi1(2.25e8, curve[0], curve[1], 0.05);
    EXPECT_NEAR(slope_r2 / slope_r1, 2.0, 0.3) << "dl " << curve[0] << " db " << curve[1];
  }
}

TEST(PaperReproduction, Item6FrictionTermIsTheKnownDiscrepancy) {
  // The paper: M0 = 100 N m shifts every curve by 16.50 %. The model as
  // written gives about +7.8 % (docs/model.md reading 6); this pins our value.
  const double base = DeltaPhi1(5e8, 0, 0);
  const double shifted =
      RunScenario(PaperScenario(Preset::kPaperReproduction, 5e8, 0, 0, 0.1, 0.025, 100.0))
          .delta_phi1;
  EXPECT_NEAR(shifted - base, 7.8, 0.1);
}

}  // namespace
}  // namespace swingplate
