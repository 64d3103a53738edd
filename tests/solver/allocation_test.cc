// The step loop allocates nothing: a run twice as long performs exactly as
// many heap allocations (the per-run buffers are reserved up front).
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "solver/simulation.h"

namespace {
std::atomic<long> g_allocations{0};
}

void* operator new(std::size_t n) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace swingplate {
namespace {

class CountingSink : public SampleSink {
 public:
  void OnSample(long, const SampleValues& s) override { sum += s[kN2]; }
  double sum = 0;
};

long AllocationsFor(double final_time, IntegratorKind integrator, FrictionMethod method) {
  Scenario s;
  s.parameters = PresetParameters(Preset::kPaperReproduction);
  ApplyDesignVariant(&s.parameters, 1e-4, 0.0);
  s.solver.integrator = integrator;
  s.solver.friction_method = method;
  s.stop.kind = StopCondition::Kind::kFinalTime;
  s.stop.final_time = 0.8;  // same reserve for both runs
  s.stop.max_time = 0.8;
  // Both runs reserve for 0.8 s; the sink stops them after different lengths.
  struct Stopper : CountingSink {
    long limit = 0;
    long seen = 0;
    void OnSample(long i, const SampleValues& v) override {
      CountingSink::OnSample(i, v);
      seen = i;
    }
    bool ShouldStop() override { return seen >= limit; }
  } stopper;
  stopper.limit = static_cast<long>(final_time * 1000);
  const long before = g_allocations.load();
  const Result<Summary> out = Simulate(s, &stopper);
  const long after = g_allocations.load();
  EXPECT_TRUE(out.ok());
  EXPECT_EQ(out->status, RunStatus::kCancelled);
  return after - before;
}

TEST(Allocation, NoAllocationPerStep) {
  for (IntegratorKind integrator :
       {IntegratorKind::kRungeKutta4, IntegratorKind::kDormandPrince45}) {
    for (FrictionMethod method : {FrictionMethod::kFixedPoint, FrictionMethod::kNewton}) {
      // The summary's series buffers are per thread and kept between runs:
      // the first run on a thread grows them, later ones reuse them.
      AllocationsFor(0.1, integrator, method);
      const long short_run = AllocationsFor(0.2, integrator, method);
      const long long_run = AllocationsFor(0.4, integrator, method);
      EXPECT_EQ(short_run, long_run);
      EXPECT_LT(short_run, 100);  // per-run buffers and messages, independent of length
    }
  }
}

}  // namespace
}  // namespace swingplate
