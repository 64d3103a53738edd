// Simulation: the run loop. Scenario -> initial state -> integrator steps, each
// stage solving the implicit friction system -> samples to a sink, events,
// summary. No I/O; scratch space is allocated once per run, never per step.
//
// A sample at step n holds the state (t_n, q_n, qdot_n) and the kinetic
// quantities (qddot, N, T, M) of the converged friction solution at that state
// (docs/model.md). Sample 0 is t = 0.
//
// Thread safety: Simulate() is reentrant; distinct runs may proceed on
// different threads. A sink is called only from the thread running Simulate().
#pragma once

#include "solver/channels.h"
#include "solver/scenario.h"
#include "solver/summary.h"
#include "status/status.h"

namespace swingplate {

struct Event {
  enum class Kind {
    kSemicycleEnd,        // phi1dot reversed; value = phi1 [rad]
    kFrictionSignChange,  // hinge `hinge` (1..6) changed sgn(thetadot); value = new sign
    kFrictionLocking,     // the run stops with RunStatus::kFrictionLocking
    kNonConvergence,      // the run stops with RunStatus::kNonConvergence
  };
  Kind kind;
  double time = 0.0;  // [s] (interpolated for kSemicycleEnd)
  long step = 0;      // sample index at or after the event
  int hinge = 0;
  double value = 0.0;
};

class SampleSink {
 public:
  virtual ~SampleSink() = default;
  // Called once per step, in order, starting with sample 0 at t = 0.
  virtual void OnSample(long index, const SampleValues& sample) = 0;
  virtual void OnEvent(const Event& /*event*/) {}
  // Polled once per step; returning true ends the run with kCancelled.
  virtual bool ShouldStop() { return false; }
  // False: the sink does not read the link angles phi3 and phi5 (they are 0
  // in its samples), which saves two atan2 per step for sinks that only
  // count samples or watch for cancellation.
  virtual bool NeedsLinkAngles() const { return true; }
};

// Resolves the initial state (equilibrium or explicit) without running.
Result<InitialState> ComputeInitialState(const Scenario& scenario);

// Runs the scenario. A non-OK Status means the scenario was invalid (nothing
// ran). Locking, non-convergence and cancellation are reported in
// Summary::status with a message; the samples delivered up to then are valid.
Result<Summary> Simulate(const Scenario& scenario, SampleSink* sink = nullptr);

}  // namespace swingplate
