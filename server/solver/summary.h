// Summary: what one run measured (docs/model.md "Integration, initial state, what
// is measured" and readings 4-5), plus the run's status and solver statistics.
//
// Thread safety: plain values.
#pragma once

#include <array>
#include <string>
#include <string_view>
#include <vector>

#include "solver/channels.h"
#include "solver/scenario.h"

namespace swingplate {

enum class RunStatus {
  kOk = 0,
  kFrictionLocking,  // eqs 11-14 have no or several solutions, or the plate
                     // stopped before the bottom (reading 5)
  kNonConvergence,   // friction iteration, equilibrium or step control failed
  kInvalid,          // the scenario was rejected (see Status)
  kCancelled,        // the sink asked to stop
  kTimeLimit,        // stop condition not reached before max_time
  kStepLimit,        // the step budget SolverOptions::max_step_attempts ran out first
};
std::string_view RunStatusName(RunStatus s);

// The static equilibrium that the run starts from (or the explicit state).
struct InitialState {
  Vector3 equilibrium_position = Vector3::Zero();  // (phi1, L1_eq, phi7_eq)
  double holding_force = 0.0;                      // F [N] along y at S4
  double equilibrium_residual = 0.0;               // max |generalized force| [N or N m]
  Vector3 position = Vector3::Zero();              // q(0) after offsets
  Vector3 velocity = Vector3::Zero();              // qdot(0)
  int iterations = 0;                              // Newton iterations
};

// Per force channel over the measured interval (0, t_end].
struct ForceStatistics {
  double min = 0.0, max = 0.0, end = 0.0;
  double time_of_min = 0.0, time_of_max = 0.0;
};

// Reading 4: a member force N_2k over the first semicycle.
struct MemberForceAnalysis {
  // False when the force still oscillates at its maximum (low damping): then
  // only the envelope statistics below are meaningful.
  bool has_smooth_rise = false;
  // End of the initial oscillatory interval: the last local extremum before
  // the monotone rise to the maximum.
  double oscillation_end_time = 0.0;   // [s]
  double oscillation_end_phi1 = 0.0;   // [rad]
  double oscillation_end_value = 0.0;  // [N] start of the smooth rise
  double maximum = 0.0;                // [N]
  double maximum_phi1 = 0.0;           // [rad]
  // Value at the last sample before the friction signs flip near the turning
  // point (reading 4); equals the value at tau_last_step when no flip occurs.
  double end_value = 0.0;  // [N]
  // Envelopes through the local maxima and minima: mid-line and half-width.
  double max_mean = 0.0;               // largest mid-line value [N]
  double amplitude_at_max_mean = 0.0;  // [N]
  double end_mean = 0.0;               // at the end of the interval [N]
  double end_amplitude = 0.0;          // [N]
  int local_extrema = 0;
};

struct SolverStatistics {
  long steps = 0;
  long rejected_steps = 0;  // adaptive integrator only
  // Adaptive integrator only: steps of min_step taken over a friction sign
  // switch (the right-hand side jumps there, so no step size meets the
  // error tolerance; the error of such a step is O(min_step x the jump)).
  long switch_steps = 0;
  long evaluations = 0;             // friction-system solves
  long friction_iterations = 0;     // summed over evaluations
  int max_friction_iterations = 0;  // largest per evaluation
  double wall_seconds = 0.0;
  double final_time = 0.0;            // [s]
  double energy_balance_error = 0.0;  // max |E(t) + W(t) - E(0)| [J]
};

// One semicycle: from the previous reversal of phi1dot (or t = 0) to this one.
struct SemicycleRecord {
  double end_time = 0.0;       // [s]
  double end_phi1 = 0.0;       // [rad]; |end_phi1| is the amplitude of the decay curve
  double friction_work = 0.0;  // [J] dissipated by the six hinges over the semicycle
  double damping_work = 0.0;   // [J] dissipated by the three dashpots
};

// Where the plate came to rest (docs/model.md "Stick-slip"), if it did.
struct RestState {
  bool at_rest = false;
  double time = 0.0;  // [s]
  double phi1 = 0.0;  // [rad]
  // The holding test there (solver/holding.h), referred to phi1 [N m].
  double driving_torque = 0.0;
  double static_capacity = 0.0;
  double holding_margin = 0.0;
  // Kinetic energy left when the plate stuck (the members' residual motion),
  // counted as dissipated by the sticking hinges [J].
  double absorbed_energy = 0.0;
};

// The most semicycles a summary lists (stop.semicycles is at most 1000; a
// run to a final time may reverse more often, the count says how often).
inline constexpr size_t kMaxRecordedSemicycles = 1000;

struct Summary {
  RunStatus status = RunStatus::kOk;
  std::string message;      // why, when status != kOk
  double failure_time = 0;  // [s] where the run stopped for status != kOk

  InitialState initial;

  // First semicycle (docs/model.md): tau is phi1dot = 0 located by interpolation;
  // tau_last_step is the last step with phi1dot still in the swing's direction
  // (how the paper prints tau).
  bool semicycle_complete = false;
  double tau = 0.0;                         // [s]
  double tau_last_step = 0.0;               // [s]
  double phi1_tau = 0.0;                    // [rad] at tau
  double phi1_last_step = 0.0;              // [rad] at tau_last_step
  double delta_phi1 = 0.0;                  // (|phi1(0)| - |phi1(tau)|) / |phi1(0)| [%]
  double max_phi1_dot = 0.0;                // max |phi1dot| over the semicycle [rad/s]
  std::vector<double> semicycle_end_times;  // every reversal of phi1dot [s]
  std::vector<double> semicycle_end_phi1;   // [rad]
  // The decay curve and the energy dissipated per semicycle (at most
  // kMaxRecordedSemicycles entries; semicycle_count counts all).
  std::vector<SemicycleRecord> semicycles;
  long semicycle_count = 0;
  RestState rest;

  // Channels kN1..kM6 (index channel - kForceChannelFirst).
  std::array<ForceStatistics, kForceChannelLast - kForceChannelFirst + 1> forces{};
  std::array<MemberForceAnalysis, 3> members{};  // N2, N4, N6

  SolverStatistics stats;

  const ForceStatistics& force(int channel) const { return forces[channel - kForceChannelFirst]; }
};

}  // namespace swingplate
