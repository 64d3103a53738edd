// Kinematics of the swinging plate (paper eqs 1-7) at a state (q, qdot), with
// exact first derivatives (Jacobians) and the velocity-product terms of the
// second derivatives, all analytic.
//
// q = (phi1, L1, phi7). With u1 = (cos phi1, sin phi1), w1 = (-sin phi1, cos phi1),
// e = (-sin phi7, cos phi7) (plate direction O2 -> O6) and n = (cos phi7, sin phi7):
//   O2 = L1 u1,  O4 = O2 + b1 e,  O6 = O2 + (b1 + b2) e,
//   r_k = O_{2k} - O_{2k-1} = L_k (cos phi_k, sin phi_k)      (eqs 1-4)
//   S_k = O_{2k-1} + d_k u_k,  S4 = O2 + b3 e + b4 n          (eqs 5-7)
// Every position p(q) has pdot = J_p qdot and pddot = J_p qddot + a_p with the
// "bias" a_p = Jdot_p qdot computed here; link length and angle likewise:
//   Lddot_k = dL_k qddot + Lddot_bias_k, phiddot_k = dphi_k qddot + phiddot_bias_k.
// Relative hinge angles (what friction sees, eq 11):
//   theta = (phi1, phi1 - phi7, phi3, phi3 - phi7, phi5, phi5 - phi7).
//
// Thread safety: pure functions of their arguments.
#pragma once

#include <Eigen/Core>
#include <array>

#include "solver/parameters.h"

namespace swingplate {

using Vector2 = Eigen::Matrix<double, 2, 1>;
using Vector6 = Eigen::Matrix<double, 6, 1>;
using RowVector3 = Eigen::Matrix<double, 1, 3>;
using Matrix23 = Eigen::Matrix<double, 2, 3>;

struct LinkKinematics {
  Vector2 u;                   // unit vector ground hinge -> plate hinge
  Vector2 w;                   // u rotated +90 degrees
  double length = 0;           // L_k = l_k + s_k
  double inverse_length = 0;   // 1 / L_k (one division per link, reused by the dynamics)
  double angle = 0;            // phi_k (phi1, phi3, phi5)
  double length_rate = 0;      // Ldot_k = sdot_k
  double angle_rate = 0;       // phidot_k
  RowVector3 d_length;         // dL_k/dq
  RowVector3 d_angle;          // dphi_k/dq
  double length_acc_bias = 0;  // Lddot_k - dL_k qddot
  double angle_acc_bias = 0;   // phiddot_k - dphi_k qddot
};

struct Kinematics {
  std::array<LinkKinematics, 3> links;
  Vector2 e, n;                 // plate directions
  Vector2 plate_hinges[3];      // O2, O4, O6
  Vector2 plate_com;            // S4
  Matrix23 plate_com_jacobian;  // dS4/dq
  Vector2 plate_com_velocity;   // S4dot
  Vector2 plate_com_acc_bias;   // Jdot_S4 qdot
  Vector6 theta;                // relative hinge angles
  Vector6 theta_rate;
};

// Ground hinge positions O1, O3, O5.
Vector2 GroundHinge(const Parameters& p, int link);

// cos and sin of the two independent angles phi1 and phi7.
struct AngleTrig {
  double cos_phi1 = 1, sin_phi1 = 0, cos_phi7 = 1, sin_phi7 = 0;
  static AngleTrig Of(double phi1, double phi7);
  // The trig of (phi1 + d1, phi7 + d7) from this one by the addition
  // theorems with Taylor series of the small increments, accurate to a few
  // ulp for |d| <= kMaxIncrement. Why: within an integration step the stage
  // angles differ from the step's start by ~h phidot, and two libm sincos
  // calls were a fifth of an evaluation's latency.
  AngleTrig Advanced(double d1, double d7) const;
  static constexpr double kMaxIncrement = 1.0 / 16.0;
};

// Fills `k` for the state (q, qdot). With compute_angles = false the link
// angles phi3, phi5 (atan2) and theta are skipped (the dynamics needs only
// their sines and rates); theta_rate is always set.
void EvaluateKinematics(const Parameters& p, const Eigen::Vector3d& q, const Eigen::Vector3d& qdot,
                        Kinematics* k, bool compute_angles = true);
// The same with the trig of q's angles given (must be AngleTrig::Of(q[0],
// q[2]) up to round-off).
void EvaluateKinematics(const Parameters& p, const Eigen::Vector3d& q, const Eigen::Vector3d& qdot,
                        const AngleTrig& trig, Kinematics* k, bool compute_angles);

// Mass centre of link k (0-based) and its velocity / acceleration bias.
inline Vector2 LinkComPosition(const Parameters& p, const Kinematics& k, int link) {
  return GroundHinge(p, link) +
         p.links[static_cast<size_t>(link)].com_distance * k.links[static_cast<size_t>(link)].u;
}

}  // namespace swingplate
