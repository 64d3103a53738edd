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

}  // namespace swingplate
