// EquationsOfMotion: the first-order system integrated by the run loop,
//   y = (q, qdot, W_friction, W_damping),  dy/dt = (qdot, qddot, P_friction, P_damping),
// where qddot comes from the converged solution of the implicit friction
// system (eqs 11-14) at (q, qdot), and the two dissipated works are integrated
// alongside so that the energy balance T + V + W = E(0) holds to the
// integrator's accuracy.
//
// Holds all scratch space (kinematics, affine loads, friction solution) so an
// evaluation allocates nothing.
//
// Starting guess of each friction solve (why: the fixed point converges by a
// roughly constant factor per iteration, so every decade the guess is closer
// saves about half an iteration). With a fixed-step integrator the k-th
// evaluation of a step follows the (k-1)-th at the same offsets in every
// step, so the change of the torque magnitudes from one evaluation to the
// next is a smooth function of time per stage: the guess is the previous
// magnitudes plus that change extrapolated (cubic) from the same stage of the
// last three steps, with the current signs. On the paper's benchmark run this
// starts ~4 decades closer than the previous solution alone (1.4 fewer
// iterations per solve). The guess only affects the iteration count; the
// stopping rule bounds the error of the result whatever the start.
//
// Thread safety: not thread-safe (mutable scratch); one instance per run.
#pragma once

#include <Eigen/Core>

#include "solver/channels.h"
#include "solver/dynamics.h"
#include "solver/friction.h"
#include "solver/kinematics.h"
#include "solver/scenario.h"

namespace swingplate {

using State = Eigen::Matrix<double, 8, 1>;

struct Evaluation {
  Kinematics kinematics;
  AffineLoads loads;
  FrictionSolution friction;
  Vector6 signs = Vector6::Zero();    // sgn(thetadot_j)
  Vector6 factors = Vector6::Zero();  // g_j of the law (= signs for eq 11)
  Eigen::Vector3d qddot = Eigen::Vector3d::Zero();
};

class EquationsOfMotion {
 public:
  EquationsOfMotion(const Parameters& p, const SolverOptions& options);

  // Evaluates dy/dt at y. Returns the friction outcome; on kConverged `dydt` is
  // valid. With compute_angles the kinematics also carries phi3, phi5, theta
  // (for samples). The evaluation is kept in last().
  //
  // `step_end` marks the evaluation at the state a step ends in (the next
  // step's start): its trig comes from libm and is the reference for the
  // next step's stages, whose trig is advanced from it by the addition
  // theorems (AngleTrig::Advanced; exact libm values at every step start, so
  // nothing accumulates from step to step). Only a step-end evaluation
  // computes the hinge forces (last().friction.forces; NaN otherwise).
  FrictionOutcome Evaluate(const State& y, State* dydt, bool compute_angles, bool step_end = true);

  const Evaluation& last() const { return eval_; }

  // Stage-level sign tracking: near the turning point the six friction signs
  // flip in different RK stages (docs/model.md reading 4). BeginStep records the
  // signs at the step's start; SignsChangedInStep tells whether any
  // evaluation since then saw different signs.
  void BeginStep() {
    step_signs_ = eval_.signs;
    signs_changed_in_step_ = false;
    stage_ = 0;
  }
  bool SignsChangedInStep() const { return signs_changed_in_step_; }
  // An adaptive integrator retries a rejected step from the same start:
  // from here on only the new attempt's evaluations count as "in the step".
  void BeginAttempt() { signs_changed_in_step_ = false; }
  long evaluations() const { return evaluations_; }
  long iterations() const { return iterations_; }
  int max_iterations() const { return max_iterations_; }

 private:
  const Parameters& params_;
  DynamicsFormulation formulation_;
  FrictionLaw law_;
  FrictionSolver solver_;
  Evaluation eval_;
  // Predictor history per stage slot (see above); change_[slot][0] is the
  // most recent change into that stage.
  static constexpr int kStageSlots = 8;
  Vector6 PredictedMagnitudes() const;
  void RecordMagnitudes(const Vector6& magnitudes);
  bool predict_ = false;
  int stage_ = kStageSlots;  // no slot before the first BeginStep
  Vector6 change_[kStageSlots][3];
  int changes_known_[kStageSlots] = {};
  Vector6 previous_magnitudes_ = Vector6::Zero();
  // Trig at the last step-end evaluation (the current step's start).
  double reference_phi1_ = 0.0, reference_phi7_ = 0.0;
  AngleTrig reference_trig_;
  bool have_reference_ = false;
  Vector6 step_signs_ = Vector6::Zero();
  bool signs_changed_in_step_ = false;
  long evaluations_ = 0;
  long iterations_ = 0;
  int max_iterations_ = 0;
};

// Fills a sample from the state and the evaluation at that state.
void FillSample(const Parameters& p, double t, const State& y, const Evaluation& e,
                SampleValues* out);

}  // namespace swingplate
