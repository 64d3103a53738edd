// Evaluate's cost before work (issue 9.1), against real servers: the plan
// (runs, sensitivities) and the response size are bounded by arithmetic on
// the request before anything is resolved, allocated or run.
#include "service/evaluate_cost.h"

#include <gtest/gtest.h>

#include <chrono>
#include <string>

#include "service_test_support.h"

namespace swingplate::testing {
namespace {

v1::EvaluateRequest SensitivityRequest(int scenarios, int parameters, int outputs) {
  v1::EvaluateRequest request;
  for (int i = 0; i < scenarios; ++i) *request.add_scenarios() = ScenarioMessage(0.01);
  for (int p = 0; p < parameters; ++p) request.mutable_sensitivity()->add_parameters("stiffness");
  for (int o = 0; o < outputs; ++o) {
    request.mutable_sensitivity()->add_outputs("delta_phi1_percent");
  }
  return request;
}

TEST(EvaluateCostTest, TheEstimateIsTheResponseSizeWithoutTheSummaries) {
  v1::EvaluateRequest request = SensitivityRequest(2, 3, 4);
  request.mutable_scenarios(0)->set_label("first");
  const service::EvaluateCost cost = service::EstimateEvaluateCost(request);
  EXPECT_EQ(cost.runs, 2u * 7u);
  EXPECT_EQ(cost.sensitivities, 24u);
  // The response those counts describe, with empty summaries and nonzero
  // derivatives that succeeded (status OK, a step): the estimate is a lower
  // bound, short only by the length bytes beyond the first of each result
  // (at most 2 here).
  v1::EvaluateResponse response;
  for (const v1::Scenario& s : request.scenarios()) {
    v1::EvaluateResult* result = response.add_results();
    result->mutable_summary()->set_label(s.label());
    for (const std::string& p : request.sensitivity().parameters()) {
      for (const std::string& o : request.sensitivity().outputs()) {
        v1::Sensitivity* x = result->add_sensitivities();
        x->set_output(o);
        x->set_parameter(p);
        x->set_derivative(1.5);
        x->set_status(v1::RUN_STATUS_OK);
        x->set_step(2e-4);
      }
    }
  }
  EXPECT_LE(cost.response_bytes, response.ByteSizeLong());
  EXPECT_GE(cost.response_bytes + 2 * 2, response.ByteSizeLong());
}

TEST(EvaluateCostTest, OneByteOverTheLimitIsRefused) {
  v1::EvaluateRequest request = SensitivityRequest(1, 1, 1);
  const service::EvaluateCost one = service::EstimateEvaluateCost(request);
  EXPECT_GT(one.response_bytes, 0u);
  service::ServiceLimits limits;
  EXPECT_TRUE(service::CheckEvaluateCost(request, limits).ok());
  limits.max_message_bytes = one.response_bytes - 1;
  ExpectQuotaFailure(service::CheckEvaluateCost(request, limits), "max_message_bytes");
}

// 499 parameters x 8,000 outputs (a request of about 160 KB within the run
// limit: 1 + 2 x 499 = 999 runs) planned 4 million derivatives and grew the
// server by more than a gigabyte before the response size was checked.
TEST(EvaluateCostTest, AHugeSensitivityPlanIsRefusedBeforeAnyWork) {
  TempDir dir;
  ChildServer child({"--db", dir.File("jobs.sqlite"), "--threads", "1"});
  ASSERT_GT(child.port(), 0);
  Stubs stubs(Connect(child.port()));
  const v1::EvaluateRequest request = SensitivityRequest(1, 499, 8000);
  const uint64_t rss_before = child.ResidentBytes();
  v1::EvaluateResponse response;
  grpc::ClientContext context;
  context.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(60));
  const grpc::Status status = stubs.sim->Evaluate(&context, request, &response);
  ExpectQuotaFailure(status, "max_message_bytes");
  EXPECT_NE(status.error_message().find("3992000 sensitivities"), std::string::npos)
      << status.error_message();
  // The request itself (160 KB) and gRPC's buffers, not the plan: the
  // stated bound is 32 MiB of growth (the plan used to take over 1 GB).
  const uint64_t rss_after = child.ResidentBytes();
  EXPECT_LT(rss_after, rss_before + (32u << 20)) << rss_before << " -> " << rss_after;
  // A plan within the limits still runs.
  grpc::ClientContext again;
  ASSERT_TRUE(stubs.sim->Evaluate(&again, SensitivityRequest(1, 2, 3), &response).ok());
  ASSERT_EQ(response.results_size(), 1);
  EXPECT_EQ(response.results(0).sensitivities_size(), 6);
}

}  // namespace
}  // namespace swingplate::testing
