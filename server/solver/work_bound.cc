#include "solver/work_bound.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace swingplate {
namespace {

constexpr std::uint64_t kMax = std::numeric_limits<std::uint64_t>::max();
constexpr double kTwoTo64 = 18446744073709551616.0;  // exactly representable

// New friction-system evaluations per attempt (the step's first stage is the
// previous step's end point).
constexpr std::uint64_t kRungeKutta4Stages = 4;
constexpr std::uint64_t kDormandPrince45Stages = 6;

}  // namespace

std::uint64_t SaturatingCeil(double x) {
  if (!(x > 0.0)) return x <= 0.0 ? 0 : kMax;  // NaN saturates
  const double c = std::ceil(x);
  return c < kTwoTo64 ? static_cast<std::uint64_t>(c) : kMax;
}

std::uint64_t SaturatingAdd(std::uint64_t a, std::uint64_t b) {
  return a > kMax - b ? kMax : a + b;
}

std::uint64_t SaturatingMultiply(std::uint64_t a, std::uint64_t b) {
  return b != 0 && a > kMax / b ? kMax : a * b;
}

double SimulatedTimeLimit(const Scenario& s) {
  return s.stop.kind == StopCondition::Kind::kFinalTime ? s.stop.final_time : s.stop.max_time;
}

RunWork WorstCaseWork(const Scenario& s) {
  const SolverOptions& o = s.solver;
  const bool rk4 = o.integrator == IntegratorKind::kRungeKutta4;
  std::uint64_t attempts = o.max_step_attempts;
  if (rk4)
    attempts = std::min(attempts, SaturatingAdd(SaturatingCeil(SimulatedTimeLimit(s) / o.step), 1));
  RunWork w;
  w.attempts = attempts;
  w.samples = SaturatingAdd(attempts, 1);
  w.evaluations = SaturatingAdd(
      SaturatingMultiply(attempts, rk4 ? kRungeKutta4Stages : kDormandPrince45Stages), 1);
  const std::uint64_t per_solve =
      o.friction_max_iterations > 0 ? static_cast<std::uint64_t>(o.friction_max_iterations) : 0;
  w.friction_iterations = SaturatingMultiply(w.evaluations, per_solve);
  return w;
}

std::uint64_t FixedStepRunSamples(const Scenario& s) {
  const SolverOptions& o = s.solver;
  if (o.integrator != IntegratorKind::kRungeKutta4 || !(o.step > 0.0)) return 0;
  const double h = o.step, limit = SimulatedTimeLimit(s);
  // Full steps are taken at n = 0, 1, ... while t = n h is short of the
  // limit by at least h: monotone in n (n h rounds monotonically), so the
  // first n where that fails is found by bisection.
  const auto full_step_at = [&](std::uint64_t n) {
    const double t = static_cast<double>(n) * h;
    return !ReachedTimeLimit(t, limit, h) && h <= limit - t;
  };
  std::uint64_t lo = 0,
                hi = std::min(SaturatingAdd(SaturatingCeil(limit / h), 2), o.max_step_attempts);
  if (full_step_at(hi)) return SaturatingAdd(hi, 1);  // the budget ends the run first
  while (lo < hi) {  // invariant: full_step_at(n) for n < lo, not at hi
    const std::uint64_t mid = lo + (hi - lo) / 2;
    if (full_step_at(mid)) {
      lo = mid + 1;
    } else {
      hi = mid;
    }
  }
  // `lo` full steps taken, t = lo h; then the shortened last step(s) as the
  // loop takes them (one, or two when t + step rounds just short of T).
  long n = static_cast<long>(lo);
  double t = static_cast<double>(n) * h;
  for (int tail = 0; tail < 8 && !ReachedTimeLimit(t, limit, h); ++tail) {
    if (static_cast<std::uint64_t>(n) >= o.max_step_attempts) break;
    const double step = std::min(h, limit - t);
    ++n;
    t = TimeAfterStep(true, n, t, step, h);
  }
  return static_cast<std::uint64_t>(n) + 1;
}

}  // namespace swingplate
