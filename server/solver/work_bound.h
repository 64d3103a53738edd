// WorstCaseWork: an upper bound on what one run of a scenario can cost,
// computed from the scenario alone before anything is allocated or run, so
// that a caller (the service's limits) can refuse a request by arithmetic.
//
// The bound holds for every scenario ValidateScenario accepts:
// - RK4 takes fixed steps h up to T (a shortened last step lands on T), at
//   most ceil(T / h) + 1 attempts (the +1 covers rounding of n h near T);
// - DP45 has no bound from T and the step sizes (a stiff case takes millions
//   of steps per simulated second): its bound is the step budget;
// - both integrators stop at SolverOptions::max_step_attempts attempts;
// with T = final_time (STOP_FINAL_TIME) or max_time (semicycle stops). An
// attempt evaluates the friction system once per new stage (RK4: 4, DP45: 6,
// first-same-as-last), plus once at t = 0; each evaluation runs at most
// friction_max_iterations iterations.
//
// All arithmetic saturates at UINT64_MAX instead of overflowing, and no
// out-of-range double is ever converted to an integer (step = 1e-300 gives
// the budget, not undefined behaviour). For a scenario that fails
// validation the numbers are defined but meaningless.
//
// Thread safety: pure function.
#pragma once

#include <cstdint>

#include "solver/scenario.h"

namespace swingplate {

struct RunWork {
  std::uint64_t attempts = 0;     // step attempts (RK4 steps; DP45 accepted + rejected)
  std::uint64_t samples = 0;      // samples a sink receives: 1 + accepted steps
  std::uint64_t evaluations = 0;  // friction-system solves: 1 + stages x attempts
  // evaluations x friction_max_iterations (the unit of work of one solve).
  std::uint64_t friction_iterations = 0;
};

// The simulated time a run covers at most [s]: final_time or max_time.
double SimulatedTimeLimit(const Scenario& scenario);

RunWork WorstCaseWork(const Scenario& scenario);

// The run loop's time arithmetic (simulation.cc uses these; the sample count
// below relies on them, so the two cannot drift apart). The run ends once t is
// within 1e-12 steps of the time limit; a step is min(h, t_limit - t); after a
// full fixed step t = n h exactly (no drift from summing h), otherwise t + step.
inline bool ReachedTimeLimit(double t, double t_limit, double nominal_step) {
  return t >= t_limit - 1e-12 * nominal_step;
}
inline double TimeAfterStep(bool fixed_step, long n, double t, double step, double h) {
  return fixed_step && step == h ? static_cast<double>(n) * h : t + step;
}

// The samples (1 + steps) an RK4 run delivers if it runs to its time limit
// (final_time or max_time) or its step budget: exact, found without running
// it (a search over n for the last full step, then the loop's own arithmetic
// for the shortened last one). A run that ends sooner (a semicycle stop,
// locking, cancellation) delivers fewer. 0 for DP45, whose steps are known
// only by taking them.
std::uint64_t FixedStepRunSamples(const Scenario& scenario);

// ceil(x) as an integer, saturated: UINT64_MAX for x >= 2^64, +inf or NaN;
// 0 for x <= 0.
std::uint64_t SaturatingCeil(double x);
std::uint64_t SaturatingAdd(std::uint64_t a, std::uint64_t b);
std::uint64_t SaturatingMultiply(std::uint64_t a, std::uint64_t b);

}  // namespace swingplate
