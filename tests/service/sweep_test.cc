// RunSweep over a real loopback connection: every point once, with the right
// parameters and the in-library summary; cartesian, zip, log spacing,
// aliases, explicit lists, per-point histories and progress.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <map>

#include "convert/scenario_conversion.h"
#include "service_test_support.h"
#include "solver/channels.h"

namespace swingplate::testing {
namespace {

class SweepTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { server_ = new InProcessServer(); }
  static void TearDownTestSuite() {
    delete server_;
    server_ = nullptr;
  }
  struct Outcome {
    grpc::Status status;
    std::optional<v1::SweepHeader> header;
    std::vector<v1::PointResult> points;
    std::vector<v1::Progress> progress;
  };
  static Outcome Run(const v1::SweepRequest& request) {
    Outcome out;
    grpc::ClientContext context;
    context.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(60));
    auto reader = server_->sim().RunSweep(&context, request);
    v1::SweepResponse r;
    while (reader->Read(&r)) {
      if (r.has_header()) out.header = r.header();
      if (r.has_point()) out.points.push_back(r.point());
      out.progress.push_back(r.progress());
    }
    out.status = reader->Finish();
    return out;
  }
  static InProcessServer* server_;
};
InProcessServer* SweepTest::server_ = nullptr;

v1::Axis* AddAxis(v1::SweepRequest* request, const std::string& field) {
  v1::Axis* axis = request->mutable_sweep()->add_axes();
  axis->set_field(field);
  return axis;
}

TEST_F(SweepTest, CartesianProductLastAxisFastestEveryPointOnce) {
  v1::SweepRequest request;
  *request.mutable_sweep()->mutable_base() = ScenarioMessage(0.05, "paper_reproduction");
  v1::ValueList* c = AddAxis(&request, "stiffness")->mutable_list();
  for (double value : {1e8, 3e8, 6e8}) c->add_values(value);
  v1::Spacing* dl = AddAxis(&request, "dl")->mutable_linear();
  dl->set_start(-1e-4);
  dl->set_stop(1e-4);
  dl->set_count(2);

  const Outcome out = Run(request);
  ASSERT_TRUE(out.status.ok()) << out.status.error_message();
  ASSERT_TRUE(out.header.has_value());
  EXPECT_EQ(out.header->total(), 6u);
  ASSERT_EQ(out.header->fields_size(), 2);
  EXPECT_EQ(out.header->fields(0), "model.stiffness_n_per_m");
  EXPECT_EQ(out.header->fields(1), "model.delta_l_m");
  ASSERT_EQ(out.points.size(), 6u);
  std::map<uint64_t, v1::PointResult> by_index;
  for (const v1::PointResult& p : out.points) EXPECT_TRUE(by_index.emplace(p.index(), p).second);
  ASSERT_EQ(by_index.size(), 6u);
  const double stiffness[] = {1e8, 3e8, 6e8}, delta_l[] = {-1e-4, 1e-4};
  for (auto& [index, point] : by_index) {
    ASSERT_EQ(point.parameters_size(), 2);
    EXPECT_EQ(point.parameters(0).value(), stiffness[index / 2]);
    EXPECT_EQ(point.parameters(1).value(), delta_l[index % 2]);
    v1::Scenario expected = request.sweep().base();
    expected.mutable_model()->set_stiffness_n_per_m(stiffness[index / 2]);
    expected.mutable_model()->set_delta_l_m(delta_l[index % 2]);
    EXPECT_TRUE(SameSummary(point.summary(), convert::ToMessage(RunInLibrary(expected).summary)))
        << "point " << index;
  }
  // Progress: with every message, done counts up to total, nothing left at the end.
  ASSERT_EQ(out.progress.size(), 7u);
  for (size_t i = 0; i < out.progress.size(); ++i) {
    EXPECT_EQ(out.progress[i].done(), i);
    EXPECT_EQ(out.progress[i].total(), 6u);
  }
  EXPECT_EQ(out.progress.back().estimated_remaining_s(), 0);
  EXPECT_GT(out.progress.back().elapsed_s(), 0);
  EXPECT_GT(out.progress[3].estimated_remaining_s(), 0);
}

TEST_F(SweepTest, ZipAndLogSpacing) {
  v1::SweepRequest request;
  *request.mutable_sweep()->mutable_base() = ScenarioMessage(0.02);
  request.mutable_sweep()->set_combination(v1::COMBINATION_ZIP);
  v1::Spacing* c = AddAxis(&request, "model.stiffness_n_per_m")->mutable_log();
  c->set_start(5e7);
  c->set_stop(6.5e8);
  c->set_count(4);
  v1::Spacing* r = AddAxis(&request, "r")->mutable_linear();
  r->set_start(0.025);
  r->set_stop(0.05);
  r->set_count(4);
  const Outcome out = Run(request);
  ASSERT_TRUE(out.status.ok()) << out.status.error_message();
  EXPECT_EQ(out.header->fields(1), "model.friction_radius_m");
  ASSERT_EQ(out.points.size(), 4u);
  for (const v1::PointResult& p : out.points) {
    const double f = static_cast<double>(p.index()) / 3;
    EXPECT_NEAR(p.parameters(0).value(), 5e7 * std::pow(6.5e8 / 5e7, f), 1e-6);
    EXPECT_NEAR(p.parameters(1).value(), 0.025 + 0.025 * f, 1e-15);
    if (p.index() == 3) {
      EXPECT_EQ(p.parameters(0).value(), 6.5e8);  // stop is inclusive and exact
      EXPECT_EQ(p.parameters(1).value(), 0.05);
    }
    v1::Scenario expected = request.sweep().base();
    expected.mutable_model()->set_stiffness_n_per_m(p.parameters(0).value());
    expected.mutable_model()->set_friction_radius_m(p.parameters(1).value());
    EXPECT_TRUE(SameSummary(p.summary(), convert::ToMessage(RunInLibrary(expected).summary)));
  }
}

TEST_F(SweepTest, ExplicitScenarioListKeepsLabels) {
  v1::SweepRequest request;
  for (int i = 0; i < 3; ++i) {
    v1::Scenario* s = request.mutable_sweep()->add_scenarios();
    *s = ScenarioMessage(0.01 * (i + 1));
    s->set_label("run-" + std::to_string(i));
  }
  const Outcome out = Run(request);
  ASSERT_TRUE(out.status.ok()) << out.status.error_message();
  EXPECT_EQ(out.header->total(), 3u);
  EXPECT_EQ(out.header->fields_size(), 0);
  ASSERT_EQ(out.points.size(), 3u);
  for (const v1::PointResult& p : out.points) {
    EXPECT_EQ(p.summary().label(), "run-" + std::to_string(p.index()));
    EXPECT_EQ(p.parameters_size(), 0);
    EXPECT_NEAR(p.summary().stats().final_time_s(), 0.01 * static_cast<double>(p.index() + 1),
                1e-9);
  }
}

TEST_F(SweepTest, PointHistoriesAreDecimatedLikeSimulate) {
  v1::SweepRequest request;
  *request.mutable_sweep()->mutable_base() = ScenarioMessage(0.2);
  v1::Axis* axis = AddAxis(&request, "phi1");
  axis->mutable_list()->add_values(-30);
  axis->mutable_list()->add_values(-20);
  request.mutable_history()->add_channels("phi1");
  request.mutable_history()->add_channels("N2");
  request.mutable_history()->set_max_samples(20);
  const Outcome out = Run(request);
  ASSERT_TRUE(out.status.ok()) << out.status.error_message();
  ASSERT_EQ(out.points.size(), 2u);
  for (const v1::PointResult& p : out.points) {
    v1::Scenario scenario = request.sweep().base();
    scenario.mutable_initial()->mutable_equilibrium()->set_phi1_deg(p.parameters(0).value());
    const ReferenceRun reference = RunInLibrary(scenario);
    const uint64_t total = reference.samples.size();
    const uint32_t k = static_cast<uint32_t>((total - 1) / 20 + 1);
    const v1::History& h = p.history();
    ASSERT_EQ(h.channels_size(), 2);
    EXPECT_EQ(h.channels(1).name(), "N2");
    EXPECT_EQ(h.decimation(), k);
    EXPECT_EQ(h.samples().count(), (total - 1) / k + 1);
    EXPECT_LE(h.samples().count(), 20u);
    const auto columns = DecodeBatch(h.samples(), 2);
    for (size_t i = 0; i < columns[0].size(); ++i) {
      EXPECT_EQ(std::memcmp(&columns[0][i], &reference.samples[i * k][kPhi1], 8), 0);
      EXPECT_EQ(std::memcmp(&columns[1][i], &reference.samples[i * k][kN2], 8), 0);
    }
    EXPECT_NEAR(columns[0][0], p.parameters(0).value() * M_PI / 180, 1e-12);
  }
}

}  // namespace
}  // namespace swingplate::testing
