// Hostile sweep sizes (issue 9): an axis count of up to 2^32 - 1, or a
// cartesian product beyond 2^64, is refused from the request's arithmetic
// alone, before any axis value or point is allocated, by RunSweep and by
// SubmitJob, against the real swingplate-server binary; the server stays up
// and its memory does not grow. Also: axis values computed by point index.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdint>
#include <string>
#include <vector>

#include "service_test_support.h"

namespace swingplate::testing {
namespace {

constexpr uint32_t kHugeCount = 4'294'967'295u;  // 2^32 - 1: 34 GB of doubles
constexpr uint64_t kRssGrowthBound = 32u << 20;  // far below one axis' 34 GB

// A generous deadline: the machine is loaded; the answer needs no work.
void SetDeadline(grpc::ClientContext* context) {
  context->set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(60));
}

v1::SweepSpec HugeSweep(uint32_t count, int axes) {
  v1::SweepSpec spec;
  *spec.mutable_base() = ScenarioMessage(0.01);
  const char* fields[] = {"stiffness", "damping", "dl"};
  for (int a = 0; a < axes; ++a) {
    v1::Axis* axis = spec.add_axes();
    axis->set_field(fields[a]);
    axis->mutable_linear()->set_start(a == 0 ? 1e8 : 0.1);
    axis->mutable_linear()->set_stop(a == 0 ? 2e8 : 0.2);
    axis->mutable_linear()->set_count(count);
  }
  return spec;
}

grpc::Status RunSweep(Stubs& stubs, const v1::SweepSpec& spec,
                      std::vector<v1::SweepResponse>* out = nullptr) {
  grpc::ClientContext context;
  SetDeadline(&context);
  v1::SweepRequest request;
  *request.mutable_sweep() = spec;
  auto reader = stubs.sim->RunSweep(&context, request);
  v1::SweepResponse response;
  while (reader->Read(&response)) {
    if (out != nullptr) out->push_back(response);
  }
  return reader->Finish();
}

grpc::Status SubmitJob(Stubs& stubs, const v1::SweepSpec& spec, const std::string& id) {
  grpc::ClientContext context;
  SetDeadline(&context);
  v1::SubmitJobRequest request;
  request.set_request_id(id);
  *request.mutable_sweep() = spec;
  v1::Job job;
  return stubs.jobs->SubmitJob(&context, request, &job);
}

void ExpectRefusedSize(const grpc::Status& status, const std::string& field) {
  EXPECT_EQ(status.error_code(), grpc::StatusCode::RESOURCE_EXHAUSTED) << status.error_message();
  ExpectQuotaFailure(status, "max_sweep_points");
  EXPECT_NE(status.error_message().find(field), std::string::npos) << status.error_message();
  EXPECT_NE(status.error_message().find("limit 100000"), std::string::npos)
      << status.error_message();
}

TEST(SweepSizeTest, HugeAxesAreRefusedBeforeAllocationAndTheServerStaysUp) {
  TempDir dir;
  ChildServer child({"--db", dir.File("jobs.sqlite"), "--threads", "1"});
  Stubs stubs(Connect(child.port()));
  ASSERT_EQ(HealthStatus(stubs.channel), 1);
  const uint64_t rss_before = child.ResidentBytes();

  const std::string count_field = "sweep.axes[0].linear.count " + std::to_string(kHugeCount);
  ExpectRefusedSize(RunSweep(stubs, HugeSweep(kHugeCount, 1)), count_field);
  ExpectRefusedSize(SubmitJob(stubs, HugeSweep(kHugeCount, 1), "huge-1"), count_field);
  ExpectRefusedSize(RunSweep(stubs, HugeSweep(4'000'000'000u, 1)),
                    "sweep.axes[0].linear.count 4000000000");
  ExpectRefusedSize(SubmitJob(stubs, HugeSweep(4'000'000'000u, 1), "huge-2"),
                    "sweep.axes[0].linear.count 4000000000");
  // Three such axes: (2^32 - 1)^3 does not fit 64 bits; the count saturates.
  const grpc::Status product = SubmitJob(stubs, HugeSweep(kHugeCount, 3), "huge-3");
  ExpectRefusedSize(product, "sweep.axes[2].linear.count");
  EXPECT_NE(product.error_message().find("more than 18446744073709551614 points"),
            std::string::npos)
      << product.error_message();
  // Zip: the size is one axis' count.
  v1::SweepSpec zip = HugeSweep(kHugeCount, 2);
  zip.set_combination(v1::COMBINATION_ZIP);
  ExpectRefusedSize(RunSweep(stubs, zip), "the sweep has 4294967295 points");

  EXPECT_EQ(HealthStatus(stubs.channel), 1);  // still SERVING
  const uint64_t rss_after = child.ResidentBytes();
  EXPECT_LT(rss_after, rss_before + kRssGrowthBound) << rss_before << " -> " << rss_after;
  // ... and still runs sweeps.
  std::vector<v1::SweepResponse> responses;
  ASSERT_TRUE(RunSweep(stubs, HugeSweep(3, 1), &responses).ok());
  EXPECT_EQ(responses.size(), 4u);  // header + 3 points
}

// Point i's axis values come from its index alone: the last axis varies
// fastest, spacing ends are exact.
TEST(SweepSizeTest, AxisValuesByPointIndex) {
  InProcessServer server;
  v1::SweepSpec spec = HugeSweep(3, 1);
  v1::Axis* list = spec.add_axes();
  list->set_field("dl");
  list->mutable_list()->add_values(-1e-4);
  list->mutable_list()->add_values(2e-4);
  std::vector<v1::SweepResponse> responses;
  ASSERT_TRUE(RunSweep(server.stubs(), spec, &responses).ok());
  std::vector<std::vector<double>> values(6);
  for (const v1::SweepResponse& r : responses) {
    if (!r.has_point()) continue;
    ASSERT_LT(r.point().index(), 6u);
    ASSERT_EQ(r.point().parameters_size(), 2);
    values[r.point().index()] = {r.point().parameters(0).value(), r.point().parameters(1).value()};
  }
  const std::vector<std::vector<double>> expected = {{1e8, -1e-4},   {1e8, 2e-4},   {1.5e8, -1e-4},
                                                     {1.5e8, 2e-4}, {2e8, -1e-4}, {2e8, 2e-4}};
  EXPECT_EQ(values, expected);
}

// A spacing's interior values are checked point by point: an integer field
// takes integral values only (point 1 of 10..11 in 3 is 10.5).
TEST(SweepSizeTest, InteriorSpacingValuesAreValidated) {
  InProcessServer server;
  v1::SweepSpec spec;
  *spec.mutable_base() = ScenarioMessage(0.01);
  v1::Axis* axis = spec.add_axes();
  axis->set_field("solver.friction_max_iterations");
  axis->mutable_linear()->set_start(10);
  axis->mutable_linear()->set_stop(11);
  axis->mutable_linear()->set_count(3);
  const grpc::Status sweep = RunSweep(server.stubs(), spec);
  ExpectBadRequest(sweep, "sweep.axes[0]");
  EXPECT_NE(sweep.error_message().find("point 1"), std::string::npos) << sweep.error_message();
  ExpectBadRequest(SubmitJob(server.stubs(), spec, "fraction"), "sweep.axes[0]");
}

}  // namespace
}  // namespace swingplate::testing
