// Channel selection and decimation of histories.
#include "solver/sample_selection.h"

#include <gtest/gtest.h>

#include "recording_sink.h"
#include "test_scenarios.h"

namespace swingplate {
namespace {

TEST(SampleSelection, SelectsNamedChannelsInOrder) {
  const std::vector<std::string> names = {"N2", "t", "phi1"};
  const Result<ChannelSelection> s = ChannelSelection::FromNames(names, "history.channels");
  ASSERT_TRUE(s.ok());
  EXPECT_EQ(s->channels(), (std::vector<int>{kN2, kTime, kPhi1}));
  EXPECT_EQ(ChannelSelection::FromNames({}, "x")->size(), size_t(kNumChannels));
}

TEST(SampleSelection, UnknownOrRepeatedChannelNamesTheEntry) {
  const std::vector<std::string> unknown = {"t", "N7"};
  const Result<ChannelSelection> a = ChannelSelection::FromNames(unknown, "history.channels");
  ASSERT_FALSE(a.ok());
  EXPECT_EQ(a.status().field(), "history.channels[1]");
  const std::vector<std::string> twice = {"t", "t"};
  EXPECT_EQ(ChannelSelection::FromNames(twice, "c").status().field(), "c[1]");
}

TEST(SampleSelection, DecimatesAndKeepsTheLastSample) {
  Scenario s = testing::PaperScenario(Preset::kAsPrinted, 5e8, 0.0, 0.0);
  s.stop.kind = StopCondition::Kind::kFinalTime;
  s.stop.final_time = 0.1005;  // 101 steps + t = 0: 102 samples
  testing::RecordingSink full;
  ASSERT_TRUE(Simulate(s, &full).ok());
  const std::vector<std::string> names = {"t", "N2"};
  std::vector<std::pair<long, std::vector<double>>> got;
  DecimatingSink sink(*ChannelSelection::FromNames(names, "c"), 10,
                      [&](long i, std::span<const double> v) {
                        got.push_back({i, {v.begin(), v.end()}});
                      });
  ASSERT_TRUE(Simulate(s, &sink).ok());
  sink.Flush();
  ASSERT_EQ(full.samples.size(), 102u);
  ASSERT_EQ(got.size(), 12u);  // steps 0, 10, ..., 100, and the last (101)
  for (size_t k = 0; k < 11; ++k) {
    EXPECT_EQ(got[k].first, long(k));
    EXPECT_EQ(got[k].second[0], full.samples[10 * k][kTime]);
    EXPECT_EQ(got[k].second[1], full.samples[10 * k][kN2]);
  }
  EXPECT_EQ(got.back().second[0], full.samples.back()[kTime]);
}

}  // namespace
}  // namespace swingplate
