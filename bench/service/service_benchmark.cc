// Service benchmark: an in-process swingplate server on a loopback port and a
// C++ gRPC client in the same process (the machine has 2 cores; the server's
// solves and the client share them). Prints one line per measurement.
//
//   1. Simulate streamed at full resolution with all channels: samples/s and
//      the overhead over the in-library solve of the same scenario.
//   2. Evaluate calls/s with one scenario per call (the optimisation loop).
//   3. The Figure 4 sweep (5 curves x 25 stiffnesses) through RunSweep.
//   4. Each of the above with 1 and with 2 worker threads.
#include <malloc.h>
#include <stdlib.h>
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "convert/scenario_conversion.h"
#if SWINGPLATE_BENCH_HEALTH
#include "grpc/health/v1/health.grpc.pb.h"
#endif
#include "service/call_log.h"
#include "service/server.h"
#include "solver/simulation.h"
#include "swingplate/v1/service.grpc.pb.h"

namespace sp = swingplate;
namespace v1 = swingplate::v1;
using Clock = std::chrono::steady_clock;

namespace {

double Seconds(Clock::time_point since) {
  return std::chrono::duration<double>(Clock::now() - since).count();
}

// CPU seconds (user + system) of the whole process so far: server and client.
double ProcessCpuSeconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec) * 1e-6;
}

// Best (smallest) of `repeat` timings of `f`.
template <typename F>
double Best(int repeat, F&& f) {
  double best = 1e300;
  for (int i = 0; i < repeat; ++i) {
    const auto t0 = Clock::now();
    f();
    best = std::min(best, Seconds(t0));
  }
  return best;
}

// The server under test: in-process (`threads` workers), or an external
// swingplate-server at `target` (host:port) so that it can be profiled alone.
class Server {
 public:
  explicit Server(std::string target) : target_(std::move(target)) {}
  explicit Server(unsigned threads) {
    char pattern[] = "/tmp/swingplate-bench-XXXXXX";
    dir_ = mkdtemp(pattern);
    sp::service::ServerOptions options;
    options.listen = "127.0.0.1:0";
    options.threads = threads;
    options.db_path = dir_ + "/jobs.sqlite";
    auto started = sp::service::SwingplateServer::Start(options);
    if (!started.ok()) {
      std::fprintf(stderr, "server: %s\n", started.status().message().c_str());
      std::exit(1);
    }
    server_ = std::move(started).value();
    target_ = "127.0.0.1:" + std::to_string(server_->port());
  }
  ~Server() {
    if (!server_) return;
    server_->Shutdown(std::chrono::milliseconds(0));
    server_.reset();
    std::filesystem::remove_all(dir_);
  }
  std::unique_ptr<v1::SimulationService::Stub> Stub() const {
    return v1::SimulationService::NewStub(Channel());
  }
  std::shared_ptr<grpc::Channel> Channel() const {
    grpc::ChannelArguments args;
    args.SetMaxReceiveMessageSize(64 << 20);
    // A separate channel per stub: separate connections, as separate clients.
    args.SetInt("bench.channel", next_channel_++);
    return grpc::CreateCustomChannel(target_, grpc::InsecureChannelCredentials(), args);
  }

 private:
  std::string target_;
  std::string dir_;
  std::unique_ptr<sp::service::SwingplateServer> server_;
  mutable int next_channel_ = 0;
};

v1::Scenario PaperScenario() {
  v1::Scenario s;
  s.set_preset("paper_reproduction");
  s.mutable_model()->set_damping_factor(0.1);
  s.mutable_model()->set_friction_radius_m(0.025);
  return s;
}

// A frictionless run of `seconds` simulated seconds at h = 1 ms: a long stream.
v1::Scenario LongScenario(double seconds) {
  v1::Scenario s;
  s.mutable_model()->set_friction_radius_m(0);
  s.mutable_stop()->set_kind(v1::STOP_FINAL_TIME);
  s.mutable_stop()->set_final_time_s(seconds);
  return s;
}

class CountingSink final : public sp::SampleSink {
 public:
  void OnSample(long, const sp::SampleValues& s) override {
    sum_ += s[sp::kPhi1];
    ++n_;
  }
  long n_ = 0;
  double sum_ = 0;
};

// In-library solve time: no sink, and a sink that touches every sample.
std::pair<double, double> LibrarySolve(const v1::Scenario& message, int repeat) {
  auto scenario = sp::convert::ResolveScenario(message);
  const double bare = Best(repeat, [&] { (void)sp::Simulate(*scenario); });
  const double sink = Best(repeat, [&] {
    CountingSink s;
    (void)sp::Simulate(*scenario, &s);
  });
  return {bare, sink};
}

// Streams the scenario (all channels unless `channels` are given); returns
// {seconds, samples}. `skip` = resume_from_sample.
std::pair<double, uint64_t> Stream(v1::SimulationService::Stub& stub, const v1::Scenario& scenario,
                                   uint32_t batch_size, std::vector<std::string> channels = {},
                                   uint64_t skip = 0) {
  v1::SimulateRequest request;
  *request.mutable_scenario() = scenario;
  request.set_batch_size(batch_size);
  request.set_resume_from_sample(skip);
  for (const std::string& c : channels) request.mutable_history()->add_channels(c);
  uint64_t samples = 0;
  const auto t0 = Clock::now();
  grpc::ClientContext context;
  auto reader = stub.Simulate(&context, request);
  v1::SimulateResponse response;
  while (reader->Read(&response)) {
    if (response.has_batch()) samples += response.batch().count();
  }
  const grpc::Status status = reader->Finish();
  if (!status.ok()) std::fprintf(stderr, "Simulate: %s\n", status.error_message().c_str());
  return {Seconds(t0), samples};
}

// Library and stream runs are interleaved and the best of each kept, so that
// load from other processes affects both alike.
void StreamingBenchmarks(const Server& server, unsigned threads) {
  auto stub = server.Stub();
  struct Case {
    const char* name;
    v1::Scenario scenario;
    int repeat;
  };
  const Case cases[] = {{"paper semicycle (1018 samples)", PaperScenario(), 30},
                        {"frictionless 100 s (100001 samples)", LongScenario(100), 8}};
  for (const Case& c : cases) {
    auto resolved = sp::convert::ResolveScenario(c.scenario);
    for (uint32_t batch : {0u, 256u, 1024u, 4096u}) {  // 0: the server default (80 KiB of data)
      uint64_t samples = 0;
      double bare = 1e300, sink = 1e300, stream = 1e300, cpu = 1e300;
      for (int r = 0; r < c.repeat; ++r) {
        bare = std::min(bare, Best(1, [&] { (void)sp::Simulate(*resolved); }));
        sink = std::min(sink, Best(1, [&] {
                          CountingSink s;
                          (void)sp::Simulate(*resolved, &s);
                        }));
        const double cpu0 = ProcessCpuSeconds();
        stream =
            std::min(stream, Best(1, [&] { samples = Stream(*stub, c.scenario, batch).second; }));
        cpu = std::min(cpu, ProcessCpuSeconds() - cpu0);
      }
      std::printf(
          "simulate  workers=%u %-36s batch=%4u  stream %8.2f ms  %5.2f M samples/s  %5.0f MB/s  "
          "library %7.2f ms (with sink %7.2f)  wall overhead %+5.1f %%  "
          "cpu (this process) %7.2f ms = %+5.1f %%\n",
          threads, c.name, batch, stream * 1e3, samples / stream / 1e6,
          samples * 39.0 * 8 / stream / 1e6, bare * 1e3, sink * 1e3, (stream / sink - 1) * 100,
          cpu * 1e3, (cpu / sink - 1) * 100);
    }
  }
}

// Where the fixed cost of a short stream goes: the same run with no samples
// sent (resumed past its end), with one channel, and with all channels.
void StreamBreakdown(const Server& server, unsigned threads) {
  auto stub = server.Stub();
  const v1::Scenario scenario = PaperScenario();
  double none = 1e300, one = 1e300, all = 1e300;
  for (int r = 0; r < 30; ++r) {
    none = std::min(none, Stream(*stub, scenario, 1024, {"t"}, 1u << 30).first);
    one = std::min(one, Stream(*stub, scenario, 1024, {"t"}).first);
    all = std::min(all, Stream(*stub, scenario, 1024).first);
  }
  std::printf(
      "simulate  workers=%u paper semicycle breakdown: no samples %.2f ms, 1 channel %.2f ms, 39 "
      "channels "
      "%.2f ms\n",
      threads, none * 1e3, one * 1e3, all * 1e3);
}

// The floor of any call on this machine: a health check (answered on gRPC's
// own thread, no worker hand-off, a few bytes each way).
void HealthCheckFloor(const Server& server, unsigned threads) {
#if SWINGPLATE_BENCH_HEALTH
  auto stub = grpc::health::v1::Health::NewStub(server.Channel());
  constexpr int kCalls = 1000;
  const double cpu0 = ProcessCpuSeconds();
  const double wall = Best(1, [&] {
    for (int i = 0; i < kCalls; ++i) {
      grpc::ClientContext context;
      grpc::health::v1::HealthCheckResponse response;
      if (!stub->Check(&context, grpc::health::v1::HealthCheckRequest(), &response).ok()) {
        std::fprintf(stderr, "health check failed\n");
      }
    }
  });
  std::printf(
      "health    workers=%u clients=1 check     %7.1f calls/s  %6.3f ms/call  cpu %6.3f ms/call  "
      "(the floor of any call)\n",
      threads, kCalls / wall, 1e3 * wall / kCalls, 1e3 * (ProcessCpuSeconds() - cpu0) / kCalls);
#else
  (void)server;
  (void)threads;
#endif
}

void EvaluateBenchmarks(const Server& server, unsigned threads) {
  // The paper semicycle, and a one-step run whose solve takes microseconds:
  // the latter is the fixed cost of a call (gRPC, hand-off to a worker,
  // conversions), which an optimisation loop pays per evaluation.
  v1::Scenario one_step = PaperScenario();
  one_step.mutable_stop()->set_kind(v1::STOP_FINAL_TIME);
  one_step.mutable_stop()->set_final_time_s(1e-3);
  for (const auto& [what, scenario] :
       {std::pair<const char*, v1::Scenario>{"semicycle", PaperScenario()},
        {"one step", one_step}}) {
    const auto [bare, sink] = LibrarySolve(scenario, 20);
    (void)sink;
    for (int clients : {1, 2}) {
      constexpr int kCallsPerClient = 150;
      std::vector<std::thread> pool;
      const auto t0 = Clock::now();
      const double cpu0 = ProcessCpuSeconds();
      for (int c = 0; c < clients; ++c) {
        pool.emplace_back([&] {
          auto stub = server.Stub();
          v1::EvaluateRequest request;
          *request.add_scenarios() = scenario;
          for (int i = 0; i < kCallsPerClient; ++i) {
            v1::EvaluateResponse response;
            grpc::ClientContext context;
            if (!stub->Evaluate(&context, request, &response).ok())
              std::fprintf(stderr, "Evaluate failed\n");
          }
        });
      }
      for (auto& t : pool) t.join();
      const double s = Seconds(t0);
      const double cpu_per_call = (ProcessCpuSeconds() - cpu0) / (clients * kCallsPerClient);
      const double rate = clients * kCallsPerClient / s;
      std::printf(
          "evaluate  workers=%u clients=%d %-9s %7.1f calls/s  %6.3f ms/call  cpu %6.3f ms/call  "
          "(in-library solve "
          "%6.3f ms = %6.1f /s per core)\n",
          threads, clients, what, rate, 1e3 / rate, cpu_per_call * 1e3, bare * 1e3, 1 / bare);
    }
  }
}

v1::SweepRequest Figure4Sweep() {
  v1::SweepRequest request;
  const double curves[5][2] = {{0, 0}, {-1e-4, 0}, {-1e-4, 0.5}, {1e-4, 0.5}, {1e-4, 0}};
  for (const auto& curve : curves) {
    for (int i = 0; i < 25; ++i) {
      v1::Scenario* s = request.mutable_sweep()->add_scenarios();
      *s = PaperScenario();
      s->mutable_model()->set_delta_l_m(curve[0]);
      s->mutable_model()->set_delta_b_m(curve[1]);
      s->mutable_model()->set_stiffness_n_per_m(5e7 + (6.5e8 - 5e7) * i / 24.0);
    }
  }
  return request;
}

void SweepBenchmarks(const Server& server, unsigned threads) {
  const v1::SweepRequest request = Figure4Sweep();
  auto stub = server.Stub();
  uint64_t points = 0;
  const double wall = Best(3, [&] {
    points = 0;
    grpc::ClientContext context;
    auto reader = stub->RunSweep(&context, request);
    v1::SweepResponse response;
    while (reader->Read(&response)) points += response.has_point() ? 1 : 0;
    if (!reader->Finish().ok()) std::fprintf(stderr, "RunSweep failed\n");
  });
  double library = 0;
  for (const v1::Scenario& s : request.sweep().scenarios()) library += LibrarySolve(s, 1).first;
  std::printf(
      "figure4   workers=%u  %3lu points  %7.1f ms through the server  (%6.1f points/s; serial "
      "in-library %7.1f ms)\n",
      threads, static_cast<unsigned long>(points), wall * 1e3, points / wall, library * 1e3);
}

}  // namespace

// Arguments: [simulate|evaluate|figure4|all] [host:port of an external server]
int main(int argc, char** argv) {
  const std::string only = argc > 1 && std::string(argv[1]) != "all" ? argv[1] : "";
  // As swingplate-server does (docs/toolchain.md section 4).
  mallopt(M_TRIM_THRESHOLD, 256 << 20);
  mallopt(M_MMAP_THRESHOLD, 8 << 20);
  sp::service::SetLogLevel(sp::service::LogLevel::kError);
  std::printf("machine: %u hardware threads\n", std::thread::hardware_concurrency());
  auto run = [&](const Server& server, unsigned threads) {
    if (only.empty() || only == "simulate") {
      StreamingBenchmarks(server, threads);
      StreamBreakdown(server, threads);
    }
    if (only.empty() || only == "evaluate") {
      HealthCheckFloor(server, threads);
      EvaluateBenchmarks(server, threads);
    }
    if (only.empty() || only == "figure4") SweepBenchmarks(server, threads);
  };
  if (argc > 2) {
    run(Server(std::string(argv[2])), 0);  // workers=0: as the external server was started
    return 0;
  }
  for (unsigned threads : {1u, 2u}) run(Server(threads), threads);
  return 0;
}
