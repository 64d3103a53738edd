// Energy: without friction and damping the total energy is conserved to RK4
// accuracy (error falling ~16-fold per halving of h); with them, the energy
// lost equals the integrated dissipation.
#include <gtest/gtest.h>

#include <cmath>

#include "recording_sink.h"
#include "solver/simulation.h"
#include "test_scenarios.h"

namespace swingplate {
namespace {

Scenario Conservative(double h) {
  Scenario s = testing::PaperScenario(Preset::kAsPrinted, 5e7, 0.0, 0.0, 0.0, 0.0, 0.0);
  s.solver.step = h;
  // An initial velocity makes a smooth, slightly asymmetric motion of all modes.
  s.initial.velocity = Eigen::Vector3d(0.0, 1e-4, 0.01);
  s.stop.kind = StopCondition::Kind::kFinalTime;
  s.stop.final_time = 1.0;
  return s;
}

struct Drift {
  double energy;    // max |E(t) - E(0)|
  double phi1_end;  // phi1 at t = 1 s
};

Drift RunConservative(const Scenario& s) {
  testing::RecordingSink sink;
  const Result<Summary> out = Simulate(s, &sink);
  EXPECT_TRUE(out.ok());
  EXPECT_EQ(out->status, RunStatus::kOk);
  double drift = 0.0;
  for (const SampleValues& v : sink.samples) {
    EXPECT_EQ(v[kFrictionWork], 0.0);
    EXPECT_EQ(v[kDampingWork], 0.0);
    drift = std::max(drift, std::abs(v[kEnergyBalance] - sink.samples.front()[kEnergyBalance]));
  }
  return {drift, sink.samples.back()[kPhi1]};
}

TEST(Energy, ConservedToRk4AccuracyWithoutDissipation) {
  const Drift d1 = RunConservative(Conservative(1e-3)), d2 = RunConservative(Conservative(5e-4)),
              d3 = RunConservative(Conservative(2.5e-4));
  const Drift reference = RunConservative(Conservative(3.125e-5));
  // The swing carries ~1e4 J; RK4 at h = 1e-3 keeps it to a fraction of a joule.
  EXPECT_LT(d1.energy, 0.01);
  // The state's global error is fourth order: ~16-fold per halving of h.
  const double s1 = std::abs(d1.phi1_end - reference.phi1_end),
               s2 = std::abs(d2.phi1_end - reference.phi1_end),
               s3 = std::abs(d3.phi1_end - reference.phi1_end);
  EXPECT_GT(s1 / s2, 12.0) << s1 << " " << s2;
  EXPECT_LT(s1 / s2, 20.0) << s1 << " " << s2;
  EXPECT_GT(s2 / s3, 12.0) << s2 << " " << s3;
  EXPECT_LT(s2 / s3, 20.0) << s2 << " " << s3;
  // The energy error falls at least as fast (RK4 on an oscillation loses
  // energy at O((omega h)^6) per step, |R(i omega h)|^2 = 1 - (omega h)^6 / 72,
  // i.e. ~32-fold per halving over a fixed time).
  EXPECT_GT(d1.energy / d2.energy, 14.0) << d1.energy << " " << d2.energy;
  EXPECT_LT(d1.energy / d2.energy, 40.0) << d1.energy << " " << d2.energy;
  EXPECT_GT(d2.energy / d3.energy, 14.0) << d2.energy << " " << d3.energy;
  EXPECT_LT(d2.energy / d3.energy, 40.0) << d2.energy << " " << d3.energy;
}

TEST(Energy, LossEqualsIntegratedDissipation) {
  for (double r : {0.025, 0.05}) {
    Scenario s = testing::PaperScenario(Preset::kAsPrinted, 2e8, 1e-4, 0.5, 0.1, r, 50.0);
    testing::RecordingSink sink;
    const Result<Summary> out = Simulate(s, &sink);
    ASSERT_TRUE(out.ok());
    ASSERT_EQ(out->status, RunStatus::kOk) << out->message;
    const SampleValues& first = sink.samples.front();
    const SampleValues& last = sink.samples.back();
    const double lost = (first[kKineticEnergy] + first[kPotentialEnergy]) -
                        (last[kKineticEnergy] + last[kPotentialEnergy]);
    const double dissipated = last[kFrictionWork] + last[kDampingWork];
    EXPECT_GT(last[kFrictionWork], 1000.0);  // friction does real work over the swing
    EXPECT_GT(last[kDampingWork], 0.0);
    // Balance to 0.1 % of what was dissipated (RK4 error incl. sign switches).
    EXPECT_NEAR(lost, dissipated, 1e-3 * dissipated) << "r = " << r;
    EXPECT_NEAR(out->stats.energy_balance_error, 0.0, 1e-3 * dissipated);
    // Work integrals never decrease.
    for (size_t i = 1; i < sink.samples.size(); ++i) {
      EXPECT_GE(sink.samples[i][kFrictionWork], sink.samples[i - 1][kFrictionWork]);
      EXPECT_GE(sink.samples[i][kDampingWork], sink.samples[i - 1][kDampingWork]);
    }
  }
}

}  // namespace
}  // namespace swingplate
