// Reading 4's statistics on synthetic signals with known answers.
#include "solver/member_force_analysis.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace swingplate {
namespace {

struct Signal {
  std::vector<double> t, phi1, v;
};

// Decaying oscillation (rate `decay`) on top of a smooth arch peaking at t = 0.6.
Signal Make(double decay, double amplitude) {
  Signal s;
  for (int i = 1; i <= 1000; ++i) {
    const double t = i * 1e-3;
    s.t.push_back(t);
    s.phi1.push_back(-0.5 + t);
    const double arch = 30000.0 - 5000.0 * (t - 0.6) * (t - 0.6);
    s.v.push_back(arch + amplitude * std::exp(-decay * t) * std::sin(2 * M_PI * t / 0.0083));
  }
  return s;
}

TEST(MemberForceAnalysis, SmoothRiseAfterDecayingOscillation) {
  const Signal s = Make(60.0, 3000.0);
  const MemberForceAnalysis a = AnalyzeMemberForce(s.t, s.phi1, s.v, s.v.size());
  EXPECT_TRUE(a.has_smooth_rise);
  EXPECT_NEAR(a.maximum, 30000.0, 1.0);
  EXPECT_NEAR(a.maximum_phi1, 0.1, 2e-3);
  EXPECT_NEAR(a.end_value, s.v.back(), 1e-9);
  // The oscillation dies below the arch's slope (~1e4 N/s) after ~0.1-0.2 s.
  EXPECT_GT(a.oscillation_end_time, 0.05);
  EXPECT_LT(a.oscillation_end_time, 0.3);
  // The rise starts at a local minimum.
  const size_t i = static_cast<size_t>(std::lround(a.oscillation_end_time * 1e3)) - 1;
  EXPECT_LT(s.v[i], s.v[i - 1]);
  EXPECT_LE(s.v[i], s.v[i + 1]);
}

TEST(MemberForceAnalysis, EnvelopesOfPersistentOscillation) {
  const Signal s = Make(0.0, 2000.0);
  const MemberForceAnalysis a = AnalyzeMemberForce(s.t, s.phi1, s.v, s.v.size());
  EXPECT_FALSE(a.has_smooth_rise);
  // Mid-line = the arch, half-width = the amplitude (sampling at ~8 points per
  // period misses the true peaks by up to 1 - cos(pi/8) ~ 8 %).
  EXPECT_NEAR(a.max_mean, 30000.0, 200.0);
  EXPECT_NEAR(a.amplitude_at_max_mean, 2000.0, 200.0);
  EXPECT_NEAR(a.end_mean, 30000.0 - 5000.0 * 0.16, 200.0);
  EXPECT_NEAR(a.end_amplitude, 2000.0, 200.0);
  EXPECT_GT(a.local_extrema, 200);
}

TEST(MemberForceAnalysis, EndStopsBeforeTheFlip) {
  const Signal s = Make(60.0, 3000.0);
  const MemberForceAnalysis a = AnalyzeMemberForce(s.t, s.phi1, s.v, 900);
  EXPECT_DOUBLE_EQ(a.end_value, s.v[899]);
}

}  // namespace
}  // namespace swingplate
