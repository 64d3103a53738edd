// Dynamics: accelerations and hinge forces as affine functions of the six
// friction torques (paper eqs 13-14),
//   qddot = qddot0 + Lambda M,   (N_j, T_j) = force0 + G M,
// computed two independent ways:
//
// * Lagrange (eq 9): A(q) qddot = F(q, qdot) - Q, Q = (dtheta/dq)^T M (eq 10),
//   with A = sum_k (J_k + m_k d_k^2) dphi_k^T dphi_k + m4 J_S4^T J_S4 + J4 e3 e3^T
//   and F from the velocity-product terms, gravity and the members' forces
//   N_2k = c_k s_k + beta_k sdot_k (eq 12) acting along dL_k. The transverse
//   plate-hinge forces then follow from each link's moment balance about its
//   ground hinge, and the ground forces from its force balance.
// * Newton-Euler: the twelve equations (force and moment about the mass centre
//   for each of the four bodies) in the twelve unknowns (qddot, T2, T4, T6,
//   ground forces), solved as one linear system.
// Both must agree (tests/solver/dynamics_test.cc).
//
// Sign conventions (docs/model.md): M_j acts on link k as -M_{2k-1} at the ground
// hinge and -M_{2k} at the plate hinge, and as +M_{2k} on the plate.
//
// Thread safety: pure functions; AffineLoads is a plain value.
#pragma once

#include <Eigen/Core>

#include "solver/kinematics.h"
#include "solver/parameters.h"

namespace swingplate {

using Matrix36 = Eigen::Matrix<double, 3, 6>;
using Vector12 = Eigen::Matrix<double, 12, 1>;
using Matrix12x6 = Eigen::Matrix<double, 12, 6>;

// Force layout: index 2(j-1) is N_j, 2(j-1)+1 is T_j, for hinges j = 1..6.
inline constexpr int ForceIndexN(int hinge) { return 2 * (hinge - 1); }
inline constexpr int ForceIndexT(int hinge) { return 2 * (hinge - 1) + 1; }

struct AffineLoads {
  Eigen::Vector3d qddot0;  // accelerations without friction
  Matrix36 qddot_gain;     // Lambda: influence of M_j on qddot (eq 13)
  Vector12 force0;         // N_j(0), T_j(0)
  Matrix12x6 force_gain;   // alpha_jk, gamma_jk (eq 14); N_2k rows are zero
};

// dtheta/dq (6x3): rows e1, e1 - e3, dphi3, dphi3 - e3, dphi5, dphi5 - e3.
Eigen::Matrix<double, 6, 3> HingeAngleJacobian(const Kinematics& k);

// Member forces N_2, N_4, N_6 (eq 12).
Eigen::Vector3d MemberForces(const Parameters& p, const Kinematics& k);

Eigen::Matrix3d MassMatrix(const Parameters& p, const Kinematics& k);
// F of eq 9 (everything but friction): velocity products, gravity, members.
Eigen::Vector3d GeneralizedForces(const Parameters& p, const Kinematics& k);

void LagrangeLoads(const Parameters& p, const Kinematics& k, AffineLoads* out);
void NewtonEulerLoads(const Parameters& p, const Kinematics& k, AffineLoads* out);

// Energies: T, V = -g sum m_i x_Si + 1/2 sum c_k s_k^2.
double KineticEnergy(const Parameters& p, const Kinematics& k, const Eigen::Vector3d& qdot);
double PotentialEnergy(const Parameters& p, const Kinematics& k);

// Dissipated powers (>= 0): sum_j M_j thetadot_j and sum_k beta_k sdot_k^2.
double FrictionPower(const Kinematics& k, const Vector6& torques);
double DampingPower(const Parameters& p, const Kinematics& k);

}  // namespace swingplate
