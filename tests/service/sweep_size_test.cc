// Hostile sweep sizes (issue 9): an axis count of up to 2^32 - 1, or a
// cartesian product beyond 2^64, is refused from the request's arithmetic
// alone, before any axis value or point is allocated, by RunSweep and by
// SubmitJob, against the real swingplate-server binary; the server stays up
// and its memory does not grow. Also: axis values computed by point index, and
// point-index ranges (service.proto, PointRange): a sweep run in parts equals
// the sweep run whole, bit for bit, with the whole sweep's indices.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <map>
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
                      std::vector<v1::SweepResponse>* out = nullptr,
                      const v1::PointRange* range = nullptr) {
  grpc::ClientContext context;
  SetDeadline(&context);
  v1::SweepRequest request;
  *request.mutable_sweep() = spec;
  if (range != nullptr) *request.mutable_point_range() = *range;
  auto reader = stubs.sim->RunSweep(&context, request);
  v1::SweepResponse response;
  while (reader->Read(&response)) {
    if (out != nullptr) out->push_back(response);
  }
  return reader->Finish();
}

grpc::Status SubmitJob(Stubs& stubs, const v1::SweepSpec& spec, const std::string& id,
                       const v1::PointRange* range = nullptr, v1::Job* job = nullptr) {
  grpc::ClientContext context;
  SetDeadline(&context);
  v1::SubmitJobRequest request;
  request.set_request_id(id);
  *request.mutable_sweep() = spec;
  if (range != nullptr) *request.mutable_point_range() = *range;
  v1::Job ignored;
  return stubs.jobs->SubmitJob(&context, request, job != nullptr ? job : &ignored);
}

v1::PointRange Range(uint64_t first, uint64_t count) {
  v1::PointRange range;
  range.set_first_point(first);
  range.set_point_count(count);
  return range;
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
  const std::vector<std::vector<double>> expected = {{1e8, -1e-4},  {1e8, 2e-4},  {1.5e8, -1e-4},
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

// Point results by index (wall time cleared, so that equal runs compare equal).
std::map<uint64_t, v1::PointResult> ByIndex(const std::vector<v1::PointResult>& results) {
  std::map<uint64_t, v1::PointResult> out;
  for (v1::PointResult r : results) {
    r.mutable_summary()->mutable_stats()->clear_wall_seconds();
    EXPECT_TRUE(out.emplace(r.index(), r).second) << "index " << r.index() << " twice";
  }
  return out;
}

std::vector<v1::PointResult> Points(const std::vector<v1::SweepResponse>& responses) {
  std::vector<v1::PointResult> out;
  for (const v1::SweepResponse& r : responses) {
    if (r.has_point()) out.push_back(r.point());
  }
  return out;
}

std::vector<v1::PointResult> JobResults(Stubs& stubs, const std::string& job_id) {
  std::vector<v1::PointResult> out;
  v1::WatchJobRequest request;
  request.set_job_id(job_id);
  grpc::ClientContext context;
  SetDeadline(&context);
  auto reader = stubs.jobs->WatchJob(&context, request);
  v1::JobUpdate update;
  while (reader->Read(&update)) {
    if (update.has_result()) out.push_back(update.result());
  }
  EXPECT_TRUE(reader->Finish().ok());
  return out;
}

bool SameResults(const std::map<uint64_t, v1::PointResult>& a,
                 const std::map<uint64_t, v1::PointResult>& b) {
  if (a.size() != b.size()) return false;
  for (const auto& [index, result] : a) {
    auto other = b.find(index);
    if (other == b.end() || other->second.SerializeAsString() != result.SerializeAsString()) {
      ADD_FAILURE() << "point " << index << " differs";
      return false;
    }
  }
  return true;
}

// 2 x 7 = 14 points in three ranges (0..4, 5..9, 10..13): the same points,
// parameters and summaries as the whole sweep, by RunSweep and by jobs.
TEST(SweepRangeTest, ASweepInThreeRangesEqualsTheWholeSweep) {
  InProcessServer server;
  v1::SweepSpec spec = LinearSweep(ScenarioMessage(0.05), "damping", 0.01, 0.2, 7);
  v1::Axis* stiffness = spec.add_axes();
  stiffness->set_field("stiffness");
  stiffness->mutable_list()->add_values(1.5e8);
  stiffness->mutable_list()->add_values(4e8);
  std::swap(*spec.mutable_axes(0), *spec.mutable_axes(1));  // stiffness slowest
  std::vector<v1::SweepResponse> whole_responses;
  ASSERT_TRUE(RunSweep(server.stubs(), spec, &whole_responses).ok());
  const auto whole = ByIndex(Points(whole_responses));
  ASSERT_EQ(whole.size(), 14u);
  EXPECT_EQ(whole_responses.front().header().sweep_points(), 14u);

  std::vector<v1::PointResult> parts, job_parts;
  const v1::PointRange ranges[] = {Range(0, 5), Range(5, 5), Range(10, 0)};  // 0: to the end
  for (const v1::PointRange& range : ranges) {
    std::vector<v1::SweepResponse> responses;
    ASSERT_TRUE(RunSweep(server.stubs(), spec, &responses, &range).ok());
    ASSERT_TRUE(responses.front().has_header());
    EXPECT_EQ(responses.front().header().total(), range.point_count() == 0 ? 4u : 5u);
    EXPECT_EQ(responses.front().header().sweep_points(), 14u);
    EXPECT_EQ(responses.back().progress().done(), responses.front().header().total());
    for (const v1::PointResult& p : Points(responses)) {
      EXPECT_GE(p.index(), range.first_point());
      parts.push_back(p);
    }
    v1::Job job;
    ASSERT_TRUE(
        SubmitJob(server.stubs(), spec, "part-" + std::to_string(range.first_point()), &range, &job)
            .ok());
    EXPECT_EQ(job.progress().total(), responses.front().header().total());
    for (const v1::PointResult& p : JobResults(server.stubs(), job.job_id())) {
      job_parts.push_back(p);
    }
  }
  EXPECT_TRUE(SameResults(ByIndex(parts), whole));
  EXPECT_TRUE(SameResults(ByIndex(job_parts), whole));
}

TEST(SweepRangeTest, RangesAreCheckedAndTheLimitAppliesToTheRange) {
  service::ServerOptions options = InProcessServer::Options();
  options.limits.max_sweep_points = 4;
  InProcessServer server(options);
  const v1::SweepSpec spec = LinearSweep(ScenarioMessage(0.01), "damping", 0.01, 0.2, 10);
  const grpc::Status whole = RunSweep(server.stubs(), spec);
  ExpectQuotaFailure(whole, "max_sweep_points");
  EXPECT_NE(whole.error_message().find("point_range"), std::string::npos) << whole.error_message();
  const v1::PointRange too_many = Range(2, 5), from_start = Range(0, 0), past = Range(10, 1),
                       over = Range(8, 3), fits = Range(6, 4);
  ExpectQuotaFailure(RunSweep(server.stubs(), spec, nullptr, &too_many), "max_sweep_points");
  ExpectQuotaFailure(SubmitJob(server.stubs(), spec, "r1", &from_start), "max_sweep_points");
  ExpectBadRequest(RunSweep(server.stubs(), spec, nullptr, &past), "point_range.first_point");
  ExpectBadRequest(SubmitJob(server.stubs(), spec, "r2", &over), "point_range.point_count");
  std::vector<v1::SweepResponse> responses;
  ASSERT_TRUE(RunSweep(server.stubs(), spec, &responses, &fits).ok());
  std::vector<uint64_t> indices;
  for (const v1::PointResult& p : Points(responses)) indices.push_back(p.index());
  std::sort(indices.begin(), indices.end());
  EXPECT_EQ(indices, (std::vector<uint64_t>{6, 7, 8, 9}));

  v1::SubmitJobRequest scenario_job;
  scenario_job.set_request_id("r3");
  *scenario_job.mutable_scenario() = ScenarioMessage(0.01);
  *scenario_job.mutable_point_range() = fits;
  grpc::ClientContext context;
  v1::Job job;
  ExpectBadRequest(server.jobs().SubmitJob(&context, scenario_job, &job), "point_range");
}

// The last three points of a 2^32 - 1 point axis: indexable without the
// axis; the last is `stop` exactly.
TEST(SweepRangeTest, TheEndOfAHugeAxis) {
  InProcessServer server;
  const v1::PointRange end = Range(kHugeCount - 3, 3);
  std::vector<v1::SweepResponse> responses;
  ASSERT_TRUE(RunSweep(server.stubs(), HugeSweep(kHugeCount, 1), &responses, &end).ok());
  const auto points = ByIndex(Points(responses));
  ASSERT_EQ(points.size(), 3u);
  EXPECT_EQ(points.at(kHugeCount - 1).parameters(0).value(), 2e8);
  EXPECT_LT(points.at(kHugeCount - 2).parameters(0).value(), 2e8);
  EXPECT_GT(points.at(kHugeCount - 3).parameters(0).value(), 2e8 - 1e-1);
}

}  // namespace
}  // namespace swingplate::testing
