// Simulate over a real loopback connection: the streamed history equals the
// in-library run bit for bit; channel selection, decimation, max_samples,
// resume and events; Evaluate agrees with Simulate's summary.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "convert/scenario_conversion.h"
#include "service_test_support.h"
#include "solver/channels.h"

namespace swingplate::testing {
namespace {

bool SameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// Expects stream column c == reference channel `channels[c]` at steps
// first*k, (first+1)*k, ...
void ExpectColumnsMatch(const std::vector<std::vector<double>>& columns,
                        const std::vector<int>& channels, const ReferenceRun& reference,
                        uint64_t decimation, uint64_t first) {
  ASSERT_EQ(columns.size(), channels.size());
  for (size_t c = 0; c < channels.size(); ++c) {
    for (size_t i = 0; i < columns[c].size(); ++i) {
      const size_t step = (first + i) * decimation;
      ASSERT_LT(step, reference.samples.size());
      const double expected = reference.samples[step][static_cast<size_t>(channels[c])];
      ASSERT_TRUE(SameBits(columns[c][i], expected))
          << "channel " << GetChannelInfo(channels[c]).name << " sample " << first + i << ": "
          << columns[c][i] << " != " << expected;
    }
  }
}

std::vector<int> AllChannels() {
  std::vector<int> all;
  for (int c = 0; c < kNumChannels; ++c) all.push_back(c);
  return all;
}

class SimulateTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { server_ = new InProcessServer(); }
  static void TearDownTestSuite() {
    delete server_;
    server_ = nullptr;
  }
  static InProcessServer* server_;
};
InProcessServer* SimulateTest::server_ = nullptr;

TEST_F(SimulateTest, FullSemicycleStreamEqualsInLibraryRunBitForBit) {
  v1::SimulateRequest request;
  *request.mutable_scenario() = ScenarioMessage(0, "paper_reproduction");
  request.mutable_scenario()->set_label("semicycle");
  const StreamRecord stream = ReadSimulate(server_->sim(), request);
  ASSERT_TRUE(stream.status.ok()) << stream.status.error_message();
  const ReferenceRun reference = RunInLibrary(request.scenario());
  ASSERT_GT(reference.samples.size(), 1000u);  // tau ~ 1.016 s at h = 1 ms

  ASSERT_TRUE(stream.header.has_value());
  EXPECT_EQ(stream.order.front(), "header");
  EXPECT_EQ(stream.order.back(), "summary");
  EXPECT_EQ(stream.header->decimation(), 1u);
  EXPECT_DOUBLE_EQ(stream.header->step_s(), 1e-3);
  ASSERT_EQ(stream.header->channels_size(), kNumChannels);
  EXPECT_EQ(stream.header->channels(kN2).name(), "N2");
  EXPECT_EQ(stream.header->channels(kN2).unit(), "N");
  // The resolved scenario states every value (J_k = 0.714 under paper_reproduction)
  // and resolves to the same run.
  EXPECT_NEAR(stream.header->resolved().model().link1().inertia_kg_m2(), 0.714, 1e-9);
  EXPECT_EQ(stream.header->resolved().label(), "semicycle");
  EXPECT_DOUBLE_EQ(stream.header->initial().phi1_deg(), -30.0);

  EXPECT_EQ(stream.SampleCount(), reference.samples.size());
  ExpectColumnsMatch(stream.Columns(), AllChannels(), reference, 1, 0);
  const ReferenceRun from_resolved = RunInLibrary(stream.header->resolved());
  ASSERT_EQ(from_resolved.samples.size(), reference.samples.size());
  EXPECT_EQ(from_resolved.samples.back(), reference.samples.back());
  ASSERT_TRUE(stream.summary.has_value());
  EXPECT_EQ(stream.summary->status(), v1::RUN_STATUS_OK);
  EXPECT_EQ(stream.summary->label(), "semicycle");
  v1::Summary expected = convert::ToMessage(reference.summary);
  expected.set_label("semicycle");
  EXPECT_TRUE(SameSummary(*stream.summary, expected));
  EXPECT_NEAR(stream.summary->tau_s(), 1.016, 0.002);
}

TEST_F(SimulateTest, BatchesAreNumberedAndContiguous) {
  v1::SimulateRequest request;
  *request.mutable_scenario() = ScenarioMessage(0.1);
  request.set_batch_size(7);
  request.set_max_batch_latency_s(3600);  // full batches even on a loaded machine
  const StreamRecord stream = ReadSimulate(server_->sim(), request);
  ASSERT_TRUE(stream.status.ok()) << stream.status.error_message();
  const ReferenceRun reference = RunInLibrary(request.scenario());
  uint64_t next = 0;
  for (size_t i = 0; i < stream.batches.size(); ++i) {
    EXPECT_EQ(stream.batches[i].sequence(), i);
    EXPECT_EQ(stream.batches[i].first_sample(), next);
    if (i + 1 < stream.batches.size()) {
      EXPECT_EQ(stream.batches[i].count(), 7u);
    }
    next += stream.batches[i].count();
  }
  EXPECT_EQ(next, reference.samples.size());
  EXPECT_EQ(stream.batches.size(), (reference.samples.size() + 6) / 7);
  ExpectColumnsMatch(stream.Columns(), AllChannels(), reference, 1, 0);
}

// Without batch_size the server fills ~80 KiB of data per message: 262
// samples with all 39 channels, 8192 (the maximum) with one.
TEST_F(SimulateTest, DefaultBatchHoldsEightyKibibytesOfData) {
  v1::SimulateRequest request;
  *request.mutable_scenario() =
      ScenarioMessage(9.0);  // 9001 samples: more than one batch each time
  request.mutable_scenario()->mutable_model()->set_friction_radius_m(0);  // no sticking before 9 s
  request.set_max_batch_latency_s(3600);  // 8192 steps can take longer than the 50 ms default
  for (const auto& [channels, expected] :
       {std::pair<int, uint32_t>{0, 262}, {1, 8192}, {20, 512}}) {
    request.mutable_history()->clear_channels();
    for (int c = 0; c < channels; ++c)
      request.mutable_history()->add_channels(std::string(GetChannelInfo(c).name));
    const StreamRecord stream = ReadSimulate(server_->sim(), request);
    ASSERT_TRUE(stream.status.ok()) << stream.status.error_message();
    ASSERT_FALSE(stream.batches.empty());
    const uint64_t total = stream.SampleCount();
    ASSERT_GT(total, expected);
    EXPECT_EQ(stream.batches[0].count(), expected) << channels << " channels";
    EXPECT_LE(stream.batches[0].data().size(), 80u * 1024u);
  }
}

TEST_F(SimulateTest, SelectedChannelsInRequestedOrderWithDecimation) {
  v1::SimulateRequest request;
  *request.mutable_scenario() = ScenarioMessage(0.2);
  request.mutable_history()->add_channels("N2");
  request.mutable_history()->add_channels("t");
  request.mutable_history()->add_channels("phi1");
  request.mutable_history()->set_decimation(3);
  request.set_batch_size(16);
  const StreamRecord stream = ReadSimulate(server_->sim(), request);
  ASSERT_TRUE(stream.status.ok()) << stream.status.error_message();
  const ReferenceRun reference = RunInLibrary(request.scenario());
  ASSERT_EQ(stream.header->channels_size(), 3);
  EXPECT_EQ(stream.header->channels(0).name(), "N2");
  EXPECT_EQ(stream.header->channels(1).name(), "t");
  EXPECT_EQ(stream.header->channels(1).unit(), "s");
  EXPECT_EQ(stream.header->decimation(), 3u);
  EXPECT_EQ(stream.SampleCount(), (reference.samples.size() - 1) / 3 + 1);
  const auto columns = stream.Columns();
  ExpectColumnsMatch(columns, {kN2, kTime, kPhi1}, reference, 3, 0);
  EXPECT_NEAR(columns[1][1], 0.003, 1e-12);  // t of decimated sample 1 is step 3
}

TEST_F(SimulateTest, MaxSamplesRaisesDecimation) {
  v1::SimulateRequest request;
  *request.mutable_scenario() = ScenarioMessage(0);  // first semicycle: length not known in advance
  request.mutable_history()->add_channels("phi1_dot");
  request.mutable_history()->set_max_samples(100);
  const StreamRecord stream = ReadSimulate(server_->sim(), request);
  ASSERT_TRUE(stream.status.ok()) << stream.status.error_message();
  const ReferenceRun reference = RunInLibrary(request.scenario());
  const uint64_t total = reference.samples.size();
  const uint64_t k = (total - 1) / 100 + 1;  // the smallest k giving <= 100 samples
  EXPECT_EQ(stream.header->decimation(), k);
  EXPECT_LE(stream.SampleCount(), 100u);
  EXPECT_GT(stream.SampleCount(), 50u);
  EXPECT_EQ(stream.SampleCount(), (total - 1) / k + 1);
  ExpectColumnsMatch(stream.Columns(), {kPhi1Dot}, reference, k, 0);
}

// RK4 with a final time: the run's length is known before it runs
// (FixedStepRunSamples), so no counting run precedes the stream; k and the
// samples are those of the rule applied to the run's actual length.
TEST_F(SimulateTest, MaxSamplesOfAFinalTimeRunFollowTheRuleWithoutACountingRun) {
  struct Case {
    double final_time_s, step_s;
    uint64_t max_samples;
    uint32_t decimation;
  };
  for (const Case& c : {Case{0.3, 1e-3, 100, 1}, Case{1.0, 7e-4, 37, 1}, Case{0.5, 3e-4, 1000, 3},
                        Case{0.2, 1e-3, 201, 1}, Case{0.2, 1e-3, 200, 1}}) {
    v1::SimulateRequest request;
    *request.mutable_scenario() = ScenarioMessage(c.final_time_s);
    request.mutable_scenario()->mutable_model()->set_friction_radius_m(0);  // runs to the end
    request.mutable_scenario()->mutable_solver()->set_step_s(c.step_s);
    request.mutable_history()->add_channels("phi1");
    request.mutable_history()->add_channels("t");
    request.mutable_history()->set_max_samples(c.max_samples);
    request.mutable_history()->set_decimation(c.decimation);
    request.set_batch_size(16);
    const StreamRecord stream = ReadSimulate(server_->sim(), request);
    ASSERT_TRUE(stream.status.ok()) << stream.status.error_message();
    const ReferenceRun reference = RunInLibrary(request.scenario());
    ASSERT_EQ(reference.summary.status, RunStatus::kOk);
    const uint64_t total = reference.samples.size();
    const uint64_t k = std::max<uint64_t>(c.decimation, (total - 1) / c.max_samples + 1);
    EXPECT_EQ(stream.header->decimation(), k) << c.final_time_s << " s, h = " << c.step_s;
    EXPECT_LE(stream.SampleCount(), c.max_samples);
    EXPECT_EQ(stream.SampleCount(), (total - 1) / k + 1);
    ExpectColumnsMatch(stream.Columns(), {kPhi1, kTime}, reference, k, 0);
  }
}

TEST_F(SimulateTest, ResumeFromSampleSendsExactlyTheRest) {
  v1::SimulateRequest request;
  *request.mutable_scenario() = ScenarioMessage(0.3);
  request.mutable_history()->set_decimation(2);
  request.set_batch_size(32);
  const StreamRecord full = ReadSimulate(server_->sim(), request);
  ASSERT_TRUE(full.status.ok());

  // A client that received the first 3 batches (96 samples) asks for the rest.
  request.set_resume_from_sample(96);
  const StreamRecord rest = ReadSimulate(server_->sim(), request);
  ASSERT_TRUE(rest.status.ok()) << rest.status.error_message();
  ASSERT_FALSE(rest.batches.empty());
  EXPECT_EQ(rest.batches.front().sequence(), 0u);
  EXPECT_EQ(rest.batches.front().first_sample(), 96u);
  EXPECT_EQ(rest.SampleCount(), full.SampleCount() - 96);

  const auto all = full.Columns();
  const auto tail = rest.Columns();
  for (size_t c = 0; c < all.size(); ++c) {
    std::vector<double> joined(all[c].begin(), all[c].begin() + 96);
    joined.insert(joined.end(), tail[c].begin(), tail[c].end());
    ASSERT_EQ(joined.size(), all[c].size());
    for (size_t i = 0; i < joined.size(); ++i)
      ASSERT_TRUE(SameBits(joined[i], all[c][i])) << c << " " << i;
  }
  EXPECT_TRUE(SameSummary(*rest.summary, *full.summary));

  // Resuming at an arbitrary, unaligned sample works the same way.
  request.set_resume_from_sample(101);
  const StreamRecord odd = ReadSimulate(server_->sim(), request);
  ASSERT_TRUE(odd.status.ok());
  EXPECT_EQ(odd.batches.front().first_sample(), 101u);
  EXPECT_EQ(odd.SampleCount(), full.SampleCount() - 101);
  EXPECT_TRUE(SameBits(odd.Columns()[kPhi1][0], all[kPhi1][101]));

  // Past the end: header and summary, no samples.
  request.set_resume_from_sample(full.SampleCount() + 10);
  const StreamRecord none = ReadSimulate(server_->sim(), request);
  ASSERT_TRUE(none.status.ok());
  EXPECT_EQ(none.SampleCount(), 0u);
  EXPECT_TRUE(none.summary.has_value());
}

TEST_F(SimulateTest, EventsMatchTheSolversEventsAndResumeSkipsEarlierOnes) {
  v1::SimulateRequest request;
  *request.mutable_scenario() = ScenarioMessage(0, "paper_reproduction");
  request.set_include_events(true);
  const StreamRecord stream = ReadSimulate(server_->sim(), request);
  ASSERT_TRUE(stream.status.ok());
  const ReferenceRun reference = RunInLibrary(request.scenario());
  ASSERT_FALSE(reference.events.empty());
  ASSERT_EQ(stream.events.size(), reference.events.size());
  bool semicycle_end = false;
  for (size_t i = 0; i < stream.events.size(); ++i) {
    EXPECT_EQ(stream.events[i].step(), static_cast<uint64_t>(reference.events[i].step));
    EXPECT_EQ(stream.events[i].time_s(), reference.events[i].time);
    EXPECT_EQ(stream.events[i].hinge(), static_cast<uint32_t>(reference.events[i].hinge));
    EXPECT_EQ(stream.events[i].value(), reference.events[i].value);
    if (stream.events[i].kind() == v1::Event::SEMICYCLE_END) {
      semicycle_end = true;
      EXPECT_NEAR(stream.events[i].time_s(), stream.summary->tau_s(), 1e-9);
    }
  }
  EXPECT_TRUE(semicycle_end);
  // Without include_events none are sent.
  request.set_include_events(false);
  EXPECT_TRUE(ReadSimulate(server_->sim(), request).events.empty());

  request.set_include_events(true);
  request.set_resume_from_sample(500);
  const StreamRecord resumed = ReadSimulate(server_->sim(), request);
  size_t expected = 0;
  for (const Event& e : reference.events) expected += e.step >= 500 ? 1 : 0;
  EXPECT_EQ(resumed.events.size(), expected);
  for (const v1::Event& e : resumed.events) EXPECT_GE(e.step(), 500u);
}

TEST_F(SimulateTest, EvaluateMatchesSimulateSummaryInRequestOrder) {
  v1::EvaluateRequest request;
  const double stiffness[] = {5e7, 2e8, 6.5e8};
  for (double c : stiffness) {
    v1::Scenario* s = request.add_scenarios();
    *s = ScenarioMessage(0, "paper_reproduction");
    s->mutable_model()->set_stiffness_n_per_m(c);
    s->set_label("c=" + std::to_string(c));
  }
  v1::EvaluateResponse response;
  grpc::ClientContext context;
  ASSERT_TRUE(server_->sim().Evaluate(&context, request, &response).ok());
  ASSERT_EQ(response.results_size(), 3);
  for (int i = 0; i < 3; ++i) {
    v1::SimulateRequest one;
    *one.mutable_scenario() = request.scenarios(i);
    one.mutable_history()->add_channels("t");
    one.mutable_history()->set_max_samples(1);
    const StreamRecord stream = ReadSimulate(server_->sim(), one);
    ASSERT_TRUE(stream.summary.has_value());
    EXPECT_EQ(response.results(i).summary().label(), request.scenarios(i).label());
    EXPECT_TRUE(SameSummary(response.results(i).summary(), *stream.summary));
  }
  // Stiffer members end the semicycle with a different phi1(tau): the order matters.
  EXPECT_NE(response.results(0).summary().phi1_tau_deg(),
            response.results(2).summary().phi1_tau_deg());
}

TEST_F(SimulateTest, SensitivitiesByCentralDifferences) {
  v1::EvaluateRequest request;
  *request.add_scenarios() = ScenarioMessage(0.01);
  auto* sens = request.mutable_sensitivity();
  sens->add_parameters("phi1");  // alias of initial.equilibrium.phi1_deg
  sens->add_parameters("model.stiffness_n_per_m");
  sens->add_outputs("initial.phi1_deg");
  sens->add_outputs("initial.l1_equilibrium_m");
  sens->set_relative_step(1e-3);
  v1::EvaluateResponse response;
  grpc::ClientContext context;
  grpc::Status status = server_->sim().Evaluate(&context, request, &response);
  ASSERT_TRUE(status.ok()) << status.error_message();
  ASSERT_EQ(response.results(0).sensitivities_size(), 4);
  const auto& s = response.results(0).sensitivities();
  // d phi1(0) / d phi1_deg is exactly 1 (a linear map, any step).
  EXPECT_EQ(s[0].parameter(), "phi1");
  EXPECT_EQ(s[0].output(), "initial.phi1_deg");
  EXPECT_NEAR(s[0].derivative(), 1.0, 1e-9);
  // The static spring stretch is (load)/c, so d L1_eq / d c = -(L1_eq - l1)/c.
  v1::EvaluateRequest plain;
  *plain.add_scenarios() = request.scenarios(0);
  v1::EvaluateResponse base;
  grpc::ClientContext context2;
  ASSERT_TRUE(server_->sim().Evaluate(&context2, plain, &base).ok());
  const double stretch = base.results(0).summary().initial().l1_equilibrium_m() - 1.0;
  EXPECT_EQ(s[3].parameter(), "model.stiffness_n_per_m");
  EXPECT_EQ(s[3].output(), "initial.l1_equilibrium_m");
  EXPECT_NEAR(s[3].derivative(), -stretch / 5e8, 1e-3 * std::abs(stretch / 5e8));
}

}  // namespace
}  // namespace swingplate::testing
