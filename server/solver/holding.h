// Holding test of the stick-slip law (docs/model.md "Stick-slip"): can the
// hinges' static friction hold the mechanism at rest at q?
//
// At rest (qdot = 0) the six hinge torques that would hold the plate are
// statically indeterminate (three equations, six torques), and the stiff
// members' fast modes are no business of friction. The test therefore does
// not resolve the torques: it compares virtual work along the motion the
// plate would slip into, the quasi-static swing d = (1, dL1, dphi7) per unit
// phi1 that stretches the members least (minimising sum_k c_k (dL_k/dq d)^2;
// for the parallelogram Dl = 0 exactly the rigid swing). Along d,
//   driving torque   = |F(q, 0) . d|            (gravity and the members, eq 9)
//   static capacity  = sum_j rho C_j |dtheta_j/dq d|,  C_j = r_j |F_j| + M_j0,
// with the reactions F_j at rest without friction and rho = mu_s / mu_d.
// Both are torques about phi1: for the rigid parallelogram m g L sin(phi)
// (with the links' share) and 6 rho M0. The plate holds when the capacity
// exceeds the driving torque: no slip along d can start.
//
// Thread safety: pure function.
#pragma once

#include <Eigen/Core>

#include "solver/parameters.h"

namespace swingplate {

struct HoldingTest {
  double driving_torque = 0.0;   // [N m] referred to phi1
  double static_capacity = 0.0;  // [N m] referred to phi1
  double margin = 0.0;           // static_capacity - driving_torque [N m]
  bool holds = false;
};

HoldingTest EvaluateHolding(const Parameters& p, const Eigen::Vector3d& q, double static_ratio);

}  // namespace swingplate
