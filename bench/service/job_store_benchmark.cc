// The job store's cost per point (issue 12 "Speed"): AddResult, the one
// transaction a finished point costs (its result and the job's progress),
// on SQLite (a file in /tmp, WAL, synchronous=NORMAL) and on PostgreSQL (a
// throwaway local cluster over its Unix socket, fsync off, as the tests start
// it: tests/service/postgres_cluster.h), next to the solve it stores: the
// paper's first semicycle (as bench/solver). The result stored is that
// solve's summary, as a job without history stores it. Report medians:
// --benchmark_repetitions=9 --benchmark_report_aggregates_only=true.
#include <benchmark/benchmark.h>

#include <filesystem>

#include "convert/scenario_conversion.h"
#include "postgres_cluster.h"
#include "reproduction/paper_figures.h"
#include "service/postgres_job_store.h"
#include "service/sqlite_job_store.h"
#include "solver/simulation.h"

namespace swingplate {
namespace {

Scenario PaperSemicycle() {
  Scenario s =
      reproduction::PaperScenario(Preset::kPaperReproduction, 5e8, 1e-4, 0.0, 0.1, 0.025, 0.0);
  s.solver.friction_method = FrictionMethod::kFixedPoint;
  s.solver.friction_tolerance = 1e-9;
  return s;
}

void SolveSemicycle(benchmark::State& state) {
  const Scenario s = PaperSemicycle();
  for (auto _ : state) {
    Result<Summary> out = Simulate(s);
    benchmark::DoNotOptimize(out);
  }
}
BENCHMARK(SolveSemicycle)->Unit(benchmark::kMillisecond);

// A point's result as a job stores it: the semicycle's summary.
v1::PointResult PointResultMessage(uint64_t index) {
  static const v1::Summary summary = [] {
    Result<Summary> out = Simulate(PaperSemicycle());
    return out.ok() ? convert::ToMessage(*out) : v1::Summary();
  }();
  v1::PointResult r;
  r.set_index(index);
  *r.mutable_summary() = summary;
  r.add_parameters()->set_value(5e8);
  return r;
}

// AddResult of one new point per iteration into a job of its own.
void StorePoints(benchmark::State& state, service::JobStore* store) {
  static int jobs = 0;
  service::StoredJob job;
  job.job.set_job_id("bench-" + std::to_string(++jobs));
  job.job.set_request_id(job.job.job_id());
  job.job.set_state(v1::JOB_STATE_RUNNING);
  if (!store->CreateJob(job).ok()) {
    state.SkipWithError("CreateJob failed");
    return;
  }
  uint64_t index = 0;
  for (auto _ : state) {
    job.job.mutable_progress()->set_done(index + 1);
    Result<uint64_t> arrival = store->AddResult(job.job, PointResultMessage(index++));
    if (!arrival.ok()) state.SkipWithError(arrival.status().message().c_str());
  }
  state.counters["result_bytes"] = static_cast<double>(PointResultMessage(0).ByteSizeLong());
}

void StorePointSqlite(benchmark::State& state) {
  static testing::TempDir dir;
  static std::unique_ptr<service::SqliteJobStore> store = [] {
    auto opened = service::SqliteJobStore::Open(dir.File("bench.sqlite"));
    return opened.ok() ? std::move(opened).value() : nullptr;
  }();
  if (!store) return state.SkipWithError("SQLite store did not open");
  StorePoints(state, store.get());
}
BENCHMARK(StorePointSqlite)->Unit(benchmark::kMicrosecond);

void StorePointPostgres(benchmark::State& state) {
  static std::unique_ptr<service::PostgresJobStore> store =
      []() -> std::unique_ptr<service::PostgresJobStore> {
    testing::PostgresCluster* cluster = testing::PostgresCluster::Shared();
    if (cluster == nullptr) return nullptr;
    service::PostgresJobStore::Options options;
    options.uri = cluster->NewDatabase();
    auto opened = service::PostgresJobStore::Open(options);
    return opened.ok() ? std::move(opened).value() : nullptr;
  }();
  if (!store) return state.SkipWithError("no PostgreSQL cluster");
  StorePoints(state, store.get());
}
BENCHMARK(StorePointPostgres)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace swingplate

BENCHMARK_MAIN();
