// Invalid requests (INVALID_ARGUMENT with BadRequest details naming the
// request field) and server limits (RESOURCE_EXHAUSTED with QuotaFailure
// naming the limit), over a real loopback connection.
#include <gtest/gtest.h>

#include "service_test_support.h"

namespace swingplate::testing {
namespace {

class ErrorsTest : public ::testing::Test {
 public:
  static void SetUpTestSuite() {
    service::ServerOptions options = InProcessServer::Options();
    options.limits.max_samples_per_call = 100'000;
    options.limits.max_simulated_time_s = 50;
    options.limits.max_sweep_points = 1000;
    options.limits.max_scenarios_per_evaluate = 8;
    options.limits.max_message_bytes = 1 << 20;
    server_ = new InProcessServer(options);
  }
  static void TearDownTestSuite() {
    delete server_;
    server_ = nullptr;
  }
  static InProcessServer* server_;
};
InProcessServer* ErrorsTest::server_ = nullptr;

grpc::Status Evaluate(const v1::EvaluateRequest& request,
                      v1::EvaluateResponse* response = nullptr) {
  v1::EvaluateResponse local;
  grpc::ClientContext context;
  return ErrorsTest::server_->sim().Evaluate(&context, request, response ? response : &local);
}

grpc::Status Sweep(const v1::SweepRequest& request, std::vector<v1::SweepResponse>* out = nullptr) {
  grpc::ClientContext context;
  auto reader = ErrorsTest::server_->sim().RunSweep(&context, request);
  v1::SweepResponse r;
  while (reader->Read(&r)) {
    if (out) out->push_back(r);
  }
  return reader->Finish();
}

TEST_F(ErrorsTest, InvalidScenarioFieldIsNamedWithTheRequestPrefix) {
  v1::SimulateRequest request;
  *request.mutable_scenario() = ScenarioMessage(0.05);
  request.mutable_scenario()->mutable_model()->set_stiffness_n_per_m(-1);
  const StreamRecord stream = ReadSimulate(server_->sim(), request);
  ExpectBadRequest(stream.status, "scenario.model.stiffness_n_per_m");
  EXPECT_NE(stream.status.error_message().find("> 0"), std::string::npos)
      << stream.status.error_message();
  EXPECT_FALSE(stream.header.has_value());

  v1::EvaluateRequest evaluate;
  *evaluate.add_scenarios() = ScenarioMessage(0.05);
  *evaluate.add_scenarios() = ScenarioMessage(0.05);
  evaluate.mutable_scenarios(1)->mutable_solver()->set_step_s(0.5);
  ExpectBadRequest(Evaluate(evaluate), "scenarios[1].solver.step_s");
}

// One FieldViolation per problem (service.proto), through the real server.
TEST_F(ErrorsTest, EveryProblemOfAScenarioIsAViolation) {
  v1::SimulateRequest request;
  *request.mutable_scenario() = ScenarioMessage(0.05);
  v1::Scenario& scenario = *request.mutable_scenario();
  scenario.mutable_model()->mutable_plate()->set_mass_kg(1e300);
  scenario.mutable_model()->mutable_link2()->set_stiffness_n_per_m(0);
  scenario.mutable_solver()->set_step_s(0.5);
  const StreamRecord stream = ReadSimulate(server_->sim(), request);
  ExpectBadRequest(stream.status, "scenario.model.plate.mass_kg");
  EXPECT_EQ(ViolationFields(stream.status),
            (std::vector<std::string>{"scenario.model.plate.mass_kg",
                                      "scenario.model.link2.stiffness_n_per_m",
                                      "scenario.solver.step_s"}));
  EXPECT_NE(stream.status.error_message().find("(and 2 more)"), std::string::npos)
      << stream.status.error_message();
}

TEST_F(ErrorsTest, InvalidHistoryOptions) {
  v1::SimulateRequest request;
  *request.mutable_scenario() = ScenarioMessage(0.05);
  request.mutable_history()->add_channels("phi1");
  request.mutable_history()->add_channels("nonsense");
  ExpectBadRequest(ReadSimulate(server_->sim(), request).status, "history.channels[1]");
  request.mutable_history()->set_channels(1, "phi1");
  ExpectBadRequest(ReadSimulate(server_->sim(), request).status, "history.channels[1]");
  request.mutable_history()->clear_channels();
  request.set_batch_size(9000);
  ExpectBadRequest(ReadSimulate(server_->sim(), request).status, "batch_size");
}

TEST_F(ErrorsTest, InvalidSweeps) {
  v1::SweepRequest request;
  *request.mutable_sweep()->mutable_base() = ScenarioMessage(0.01);
  ExpectBadRequest(Sweep(request), "sweep.axes");  // neither axes nor scenarios

  v1::Axis* axis = request.mutable_sweep()->add_axes();
  axis->set_field("model.no_such_field");
  axis->mutable_list()->add_values(1);
  ExpectBadRequest(Sweep(request), "sweep.axes[0].field");

  axis->set_field("stiffness");
  axis->mutable_list()->add_values(-5);  // point 1 is invalid
  const grpc::Status bad_value = Sweep(request);
  ExpectBadRequest(bad_value, "sweep.axes[0]");
  EXPECT_NE(bad_value.error_message().find("point 1"), std::string::npos)
      << bad_value.error_message();

  axis->clear_list();
  axis->mutable_log()->set_start(0);
  axis->mutable_log()->set_stop(1e8);
  axis->mutable_log()->set_count(3);
  ExpectBadRequest(Sweep(request), "sweep.axes[0].log.start");

  axis->mutable_linear()->set_start(1e8);
  axis->mutable_linear()->set_stop(2e8);
  axis->mutable_linear()->set_count(0);
  ExpectBadRequest(Sweep(request), "sweep.axes[0].linear.count");

  axis->mutable_linear()->set_count(3);
  v1::Axis* second = request.mutable_sweep()->add_axes();
  second->set_field("model.stiffness_n_per_m");  // the same field as the alias
  second->mutable_list()->add_values(1e8);
  ExpectBadRequest(Sweep(request), "sweep.axes[1].field");

  // Viscosity and damping factor of one level clear each other when set: two
  // axes on them would sweep neither (a fuzzer finding); other levels are free.
  v1::SweepRequest exclusive = request;
  exclusive.mutable_sweep()->mutable_axes(0)->set_field("model.link2.damping_factor");
  exclusive.mutable_sweep()->mutable_axes(1)->set_field("model.link2.viscosity_n_s_per_m");
  const grpc::Status both = Sweep(exclusive);
  ExpectBadRequest(both, "sweep.axes[1].field");
  EXPECT_NE(both.error_message().find("exclusive"), std::string::npos) << both.error_message();
  exclusive.mutable_sweep()->mutable_axes(1)->set_field("model.link3.viscosity_n_s_per_m");
  exclusive.mutable_sweep()->mutable_axes(1)->mutable_list()->set_values(0, 2e4);
  exclusive.mutable_sweep()->mutable_axes(0)->clear_linear();
  exclusive.mutable_sweep()->mutable_axes(0)->mutable_list()->add_values(0.2);
  EXPECT_TRUE(Sweep(exclusive).ok());

  second->set_field("dl");
  request.mutable_sweep()->set_combination(v1::COMBINATION_ZIP);  // 3 vs 1 values
  ExpectBadRequest(Sweep(request), "sweep.axes[1]");

  // An unknown combination is refused (it was taken as cartesian).
  v1::SweepRequest unknown_combination = request;
  unknown_combination.mutable_sweep()->set_combination(static_cast<v1::Combination>(18));
  ExpectBadRequest(Sweep(unknown_combination), "sweep.combination");

  // A problem of the base scenario is reported under sweep.base.
  request.mutable_sweep()->set_combination(v1::COMBINATION_CARTESIAN);
  request.mutable_sweep()->mutable_base()->mutable_model()->set_gravity_m_s2(-1);
  ExpectBadRequest(Sweep(request), "sweep.base.model.gravity_m_s2");

  v1::SweepRequest explicit_list;
  *explicit_list.mutable_sweep()->add_scenarios() = ScenarioMessage(0.01);
  *explicit_list.mutable_sweep()->add_scenarios() = ScenarioMessage(0.01);
  explicit_list.mutable_sweep()->mutable_scenarios(1)->mutable_stop()->set_final_time_s(-1);
  ExpectBadRequest(Sweep(explicit_list), "sweep.scenarios[1].stop.final_time_s");
}

TEST_F(ErrorsTest, InvalidSensitivityRequests) {
  v1::EvaluateRequest request;
  *request.add_scenarios() = ScenarioMessage(0.01);
  request.mutable_sensitivity()->add_parameters("stiffness");
  request.mutable_sensitivity()->add_outputs("no_such_output");
  ExpectBadRequest(Evaluate(request), "sensitivity.outputs[0]");
  request.mutable_sensitivity()->set_outputs(0, "delta_phi1_percent");
  request.mutable_sensitivity()->add_parameters("bogus");
  ExpectBadRequest(Evaluate(request), "sensitivity.parameters[1]");
  request.mutable_sensitivity()->mutable_parameters()->RemoveLast();
  request.mutable_sensitivity()->set_relative_step(2);
  ExpectBadRequest(Evaluate(request), "sensitivity.relative_step");
  ExpectBadRequest(Evaluate(v1::EvaluateRequest()), "scenarios");
}

TEST_F(ErrorsTest, LimitsAnswerResourceExhaustedNamingTheLimit) {
  v1::SimulateRequest request;
  *request.mutable_scenario() = ScenarioMessage(60);  // limit 50 s
  ExpectQuotaFailure(ReadSimulate(server_->sim(), request).status, "max_simulated_time_s");

  *request.mutable_scenario() = ScenarioMessage(20);
  request.mutable_scenario()->mutable_solver()->set_step_s(1e-4);  // 200,000 steps, limit 100,000
  ExpectQuotaFailure(ReadSimulate(server_->sim(), request).status, "max_samples_per_call");

  // A step far below any useful one: the bound saturates at the step budget
  // (solver.max_step_attempts, default 1e8) instead of an out-of-range cast.
  request.mutable_scenario()->mutable_solver()->set_step_s(1e-300);
  const grpc::Status tiny = ReadSimulate(server_->sim(), request).status;
  ExpectQuotaFailure(tiny, "max_samples_per_call");
  EXPECT_NE(tiny.error_message().find("up to 100000000 steps"), std::string::npos)
      << tiny.error_message();

  *request.mutable_scenario() = ScenarioMessage(0.05);
  request.set_batch_size(8192);  // 8192 x 39 x 8 bytes > 1 MiB
  ExpectQuotaFailure(ReadSimulate(server_->sim(), request).status, "max_message_bytes");

  v1::EvaluateRequest evaluate;
  for (int i = 0; i < 9; ++i) *evaluate.add_scenarios() = ScenarioMessage(0.01);
  ExpectQuotaFailure(Evaluate(evaluate), "max_scenarios_per_evaluate");
  evaluate.mutable_scenarios()->DeleteSubrange(0, 6);  // 3 scenarios x (1 + 2 x 2) runs > 8
  evaluate.mutable_sensitivity()->add_parameters("stiffness");
  evaluate.mutable_sensitivity()->add_parameters("r");
  evaluate.mutable_sensitivity()->add_outputs("max_phi1_dot_rad_s");
  ExpectQuotaFailure(Evaluate(evaluate), "max_scenarios_per_evaluate");

  v1::SweepRequest sweep;
  for (const char* field : {"stiffness", "damping"}) {
    v1::Axis* axis = sweep.mutable_sweep()->add_axes();
    axis->set_field(field);
    axis->mutable_linear()->set_start(0.01);
    axis->mutable_linear()->set_stop(0.2);
    axis->mutable_linear()->set_count(100);  // 10,000 points, limit 1000
  }
  sweep.mutable_sweep()->mutable_axes(0)->mutable_linear()->set_start(1e8);
  sweep.mutable_sweep()->mutable_axes(0)->mutable_linear()->set_stop(2e8);
  ExpectQuotaFailure(Sweep(sweep), "max_sweep_points");

  v1::SweepRequest with_history;
  with_history.mutable_sweep()->add_axes()->set_field("stiffness");
  with_history.mutable_sweep()->mutable_axes(0)->mutable_list()->add_values(1e8);
  *with_history.mutable_sweep()->mutable_base() = ScenarioMessage(0.01);
  with_history.mutable_history()->set_max_samples(10'000);  // 10,000 x 39 x 8 bytes > 1 MiB
  ExpectQuotaFailure(Sweep(with_history), "max_message_bytes");
}

// DP45's steps are known only by taking them: a run that would take more
// than max_samples_per_call (here 100,000; this one takes 121,857 accepted
// and 25,147 rejected steps, T / max_step is only 20,000) ends at the limit
// with RUN_STATUS_STEP_LIMIT naming it instead of running on; Evaluate and a
// sweep point stop the same way, the same run well within it is untouched.
TEST_F(ErrorsTest, AnAdaptiveRunStopsAtTheSampleLimit) {
  v1::Scenario scenario = ScenarioMessage(20);
  scenario.mutable_model()->set_friction_radius_m(0);
  v1::SolverOptions* solver = scenario.mutable_solver();
  solver->set_integrator(v1::INTEGRATOR_DORMAND_PRINCE_45);
  solver->set_relative_tolerance(1e-13);
  solver->set_absolute_tolerance(1e-15);
  v1::SimulateRequest request;
  *request.mutable_scenario() = scenario;
  const StreamRecord run = ReadSimulate(server_->sim(), request);
  ASSERT_TRUE(run.status.ok()) << run.status.error_message();
  ASSERT_TRUE(run.summary.has_value());
  EXPECT_EQ(run.summary->status(), v1::RUN_STATUS_STEP_LIMIT) << run.summary->message();
  EXPECT_NE(run.summary->message().find("100000"), std::string::npos) << run.summary->message();
  EXPECT_LE(run.SampleCount(), 100'001u);
  EXPECT_LT(run.summary->stats().final_time_s(), 20.0);

  v1::EvaluateRequest evaluate;
  *evaluate.add_scenarios() = scenario;
  v1::EvaluateResponse evaluated;
  ASSERT_TRUE(Evaluate(evaluate, &evaluated).ok());
  ASSERT_EQ(evaluated.results_size(), 1);
  EXPECT_EQ(evaluated.results(0).summary().status(), v1::RUN_STATUS_STEP_LIMIT);

  scenario.mutable_stop()->set_final_time_s(2);  // about 12,000 steps
  *request.mutable_scenario() = scenario;
  const StreamRecord short_run = ReadSimulate(server_->sim(), request);
  ASSERT_TRUE(short_run.summary.has_value());
  EXPECT_EQ(short_run.summary->status(), v1::RUN_STATUS_OK) << short_run.summary->message();
}

TEST_F(ErrorsTest, ModelInfoReportsTheLimits) {
  v1::ModelInfo info;
  grpc::ClientContext context;
  ASSERT_TRUE(server_->sim().GetModelInfo(&context, v1::GetModelInfoRequest(), &info).ok());
  EXPECT_EQ(info.limits().max_samples_per_call(), 100'000u);
  EXPECT_EQ(info.limits().max_simulated_time_s(), 50);
  EXPECT_EQ(info.limits().max_sweep_points(), 1000u);
  EXPECT_EQ(info.limits().max_scenarios_per_evaluate(), 8u);
  EXPECT_EQ(info.limits().max_message_bytes(), 1u << 20);
  EXPECT_EQ(info.limits().max_concurrent_jobs(), 16u);
  EXPECT_GE(info.channels_size(), 39);
  EXPECT_FALSE(info.aliases().empty());
  EXPECT_FALSE(info.parameters().empty());
}

}  // namespace
}  // namespace swingplate::testing
