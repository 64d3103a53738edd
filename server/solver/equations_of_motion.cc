#include "solver/equations_of_motion.h"

#include <algorithm>
#include <cmath>

namespace swingplate {

EquationsOfMotion::EquationsOfMotion(const Parameters& p, const SolverOptions& options)
    : params_(p),
      formulation_(options.formulation),
      law_(FrictionLaw::FromParameters(p)),
      solver_(law_, options.friction_method, options.friction_tolerance,
              options.friction_max_iterations) {
  previous_magnitudes_ = law_.torque;  // the paper's M[0] = M_j0
  // Stages sit at fixed offsets only with a fixed step.
  predict_ = options.integrator == IntegratorKind::kRungeKutta4;
}

Vector6 EquationsOfMotion::PredictedMagnitudes() const {
  if (!predict_ || stage_ >= kStageSlots) return previous_magnitudes_;
  const Vector6* d = change_[stage_];
  switch (changes_known_[stage_]) {
    case 0:
      return previous_magnitudes_;
    case 1:
      return previous_magnitudes_ + d[0];
    case 2:
      return previous_magnitudes_ + 2.0 * d[0] - d[1];
    default:
      return previous_magnitudes_ + 3.0 * (d[0] - d[1]) + d[2];
  }
}

void EquationsOfMotion::RecordMagnitudes(const Vector6& magnitudes) {
  if (predict_ && stage_ < kStageSlots) {
    Vector6* d = change_[stage_];
    d[2] = d[1];
    d[1] = d[0];
    d[0] = magnitudes - previous_magnitudes_;
    changes_known_[stage_] = std::min(changes_known_[stage_] + 1, 3);
  }
  previous_magnitudes_ = magnitudes;
}

FrictionOutcome EquationsOfMotion::Evaluate(const State& y, State* dydt, bool compute_angles,
                                            bool step_end) {
  const Eigen::Vector3d q = y.head<3>();
  const Eigen::Vector3d qdot = y.segment<3>(3);
  AngleTrig trig;
  const double d1 = q[0] - reference_phi1_, d7 = q[2] - reference_phi7_;
  if (!step_end && have_reference_ && std::abs(d1) <= AngleTrig::kMaxIncrement &&
      std::abs(d7) <= AngleTrig::kMaxIncrement) {
    trig = reference_trig_.Advanced(d1, d7);
  } else {
    trig = AngleTrig::Of(q[0], q[2]);
    if (step_end) {
      reference_phi1_ = q[0];
      reference_phi7_ = q[2];
      reference_trig_ = trig;
      have_reference_ = true;
    }
  }
  EvaluateKinematics(params_, q, qdot, trig, &eval_.kinematics, compute_angles);
  if (formulation_ == DynamicsFormulation::kNewtonEuler) {
    NewtonEulerLoads(params_, eval_.kinematics, &eval_.loads);
  } else {
    LagrangeLoads(params_, eval_.kinematics, &eval_.loads);
  }
  eval_.signs = FrictionSigns(eval_.kinematics.theta_rate);
  if (eval_.signs != step_signs_) signs_changed_in_step_ = true;
  eval_.factors = FrictionFactors(law_, eval_.kinematics.theta_rate, eval_.signs);
  const Vector6 start = eval_.factors.cwiseProduct(PredictedMagnitudes());
  // Hinge forces are read only from step-end evaluations (samples).
  solver_.Solve(eval_.loads, eval_.factors, start, &eval_.friction, /*with_forces=*/step_end);
  ++evaluations_;
  iterations_ += eval_.friction.iterations;
  max_iterations_ = std::max(max_iterations_, eval_.friction.iterations);
  if (eval_.friction.outcome != FrictionOutcome::kConverged) return eval_.friction.outcome;
  // The predicted quantity is the capacity r_j |F_j| + M_j0 = |M_j| / |g_j|
  // (|g_j| = 1 under eq 11). Hinges at rest (g_j ~ 0) carry no information: keep M0.
  Vector6 magnitudes = eval_.friction.torques.cwiseAbs();
  for (int j = 0; j < 6; ++j) {
    const double g = std::abs(eval_.factors[j]);
    if (eval_.signs[j] == 0.0 || g < 1e-6) {
      magnitudes[j] = law_.torque[j];
    } else if (g != 1.0) {
      magnitudes[j] /= g;
    }
  }
  RecordMagnitudes(magnitudes);
  ++stage_;
  eval_.qddot = eval_.loads.qddot0 + eval_.loads.qddot_gain * eval_.friction.torques;  // eq 13
  dydt->head<3>() = qdot;
  dydt->segment<3>(3) = eval_.qddot;
  (*dydt)[6] = FrictionPower(eval_.kinematics, eval_.friction.torques);
  (*dydt)[7] = DampingPower(params_, eval_.kinematics);
  return FrictionOutcome::kConverged;
}

void FillSample(const Parameters& p, double t, const State& y, const Evaluation& e,
                SampleValues* out) {
  SampleValues& s = *out;
  const Kinematics& k = e.kinematics;
  s[kTime] = t;
  for (int i = 0; i < 3; ++i) {
    s[kPhi1 + i] = y[i];
    s[kPhi1Dot + i] = y[3 + i];
    s[kPhi1DDot + i] = e.qddot[i];
  }
  s[kPhi3] = k.links[1].angle;
  s[kPhi5] = k.links[2].angle;
  for (int i = 0; i < 3; ++i)
    s[kS1 + i] = k.links[static_cast<size_t>(i)].length - p.links[static_cast<size_t>(i)].length;
  for (int j = 0; j < 6; ++j) {
    s[kN1 + j] = e.friction.forces[ForceIndexN(j + 1)];
    s[kT1 + j] = e.friction.forces[ForceIndexT(j + 1)];
    s[kM1 + j] = e.friction.torques[j];
  }
  const Eigen::Vector3d qdot = y.segment<3>(3);
  s[kKineticEnergy] = KineticEnergy(p, k, qdot);
  s[kPotentialEnergy] = PotentialEnergy(p, k);
  s[kFrictionWork] = y[6];
  s[kDampingWork] = y[7];
  s[kEnergyBalance] = s[kKineticEnergy] + s[kPotentialEnergy] + y[6] + y[7];
  s[kFrictionIterations] = e.friction.iterations;
}

}  // namespace swingplate
