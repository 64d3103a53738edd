// Simulate's full-resolution overhead over the in-library solve (Google
// Benchmark; issue 13.1's target: <= 10 %). Each iteration solves the
// scenario in-library (with a sink that reads every sample) and streams it
// from an in-process server over loopback to a C++ client in this process,
// all 39 channels at the default batch size and flush interval; the two are
// interleaved so that load from other processes affects both alike, and the
// counters report the best of each and their ratio.
//
// Run: build/bench/service/simulate_overhead_benchmark
//      [--benchmark_min_time=...]   (each iteration takes ~0.1-0.3 s)
#include <benchmark/benchmark.h>
#include <stdlib.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include "convert/scenario_conversion.h"
#include "service/server.h"
#include "solver/simulation.h"
#include "swingplate/v1/service.grpc.pb.h"

namespace sp = swingplate;
namespace v1 = swingplate::v1;
using Clock = std::chrono::steady_clock;

namespace {

double Since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

class ReadingSink final : public sp::SampleSink {
 public:
  void OnSample(long, const sp::SampleValues& s) override { sum_ += s[sp::kPhi1]; }
  double sum_ = 0;
};

// A frictionless run of `seconds` at h = 1 ms (never locks: a long stream),
// or the paper's semicycle.
v1::Scenario Scenario(double seconds) {
  v1::Scenario s;
  if (seconds == 0) {
    s.set_preset("paper_reproduction");
    return s;
  }
  s.mutable_model()->set_friction_radius_m(0);
  s.mutable_stop()->set_kind(v1::STOP_FINAL_TIME);
  s.mutable_stop()->set_final_time_s(seconds);
  return s;
}

void SimulateOverInLibrary(benchmark::State& state) {
  char pattern[] = "/tmp/swingplate-bench-XXXXXX";
  const std::string dir = mkdtemp(pattern);
  sp::service::ServerOptions options;
  options.listen = "127.0.0.1:0";
  options.threads = static_cast<unsigned>(state.range(1));
  options.db_path = dir + "/jobs.sqlite";
  auto server = sp::service::SwingplateServer::Start(options);
  if (!server.ok()) {
    state.SkipWithError(server.status().message().c_str());
    return;
  }
  grpc::ChannelArguments args;
  args.SetMaxReceiveMessageSize(64 << 20);
  auto stub = v1::SimulationService::NewStub(grpc::CreateCustomChannel(
      "127.0.0.1:" + std::to_string((*server)->port()), grpc::InsecureChannelCredentials(), args));

  v1::SimulateRequest request;
  *request.mutable_scenario() = Scenario(static_cast<double>(state.range(0)));
  const auto scenario = sp::convert::ResolveScenario(request.scenario());
  double best_library = 1e300, best_stream = 1e300;
  uint64_t samples = 0;
  for (auto _ : state) {
    auto t0 = Clock::now();
    ReadingSink sink;
    (void)sp::Simulate(*scenario, &sink);
    best_library = std::min(best_library, Since(t0));
    benchmark::DoNotOptimize(sink.sum_);

    t0 = Clock::now();
    grpc::ClientContext context;
    auto reader = stub->Simulate(&context, request);
    v1::SimulateResponse response;
    samples = 0;
    while (reader->Read(&response)) samples += response.has_batch() ? response.batch().count() : 0;
    if (!reader->Finish().ok()) state.SkipWithError("Simulate failed");
    const double stream = Since(t0);
    best_stream = std::min(best_stream, stream);
    state.SetIterationTime(stream);
  }
  state.counters["samples"] = static_cast<double>(samples);
  state.counters["library_ms"] = best_library * 1e3;
  state.counters["stream_ms"] = best_stream * 1e3;
  state.counters["overhead_pct"] = (best_stream / best_library - 1) * 100;
  (*server)->Shutdown(std::chrono::milliseconds(0));
  server->reset();
  std::filesystem::remove_all(dir);
}

// Args: simulated seconds (0 = the paper's semicycle), server workers.
BENCHMARK(SimulateOverInLibrary)
    ->ArgNames({"seconds", "workers"})
    ->Args({100, 1})
    ->Args({100, 2})
    ->Args({0, 1})
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond)
    ->MinTime(2.0);

}  // namespace

BENCHMARK_MAIN();
