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

// ceil(x) as an integer, saturated: UINT64_MAX for x >= 2^64, +inf or NaN;
// 0 for x <= 0.
std::uint64_t SaturatingCeil(double x);
std::uint64_t SaturatingAdd(std::uint64_t a, std::uint64_t b);
std::uint64_t SaturatingMultiply(std::uint64_t a, std::uint64_t b);

}  // namespace swingplate
