#include "solver/kinematics.h"

#include <cmath>

namespace swingplate {
Vector2 GroundHinge(const Parameters& p, int link) {
  switch (link) {
    case 0:
      return Vector2(0.0, 0.0);
    case 1:
      return Vector2(0.0, p.b1);
    default:
      return Vector2(0.0, p.b1 + p.b2);
  }
}

AngleTrig AngleTrig::Of(double phi1, double phi7) {
  return {std::cos(phi1), std::sin(phi1), std::cos(phi7), std::sin(phi7)};
}

namespace {

// cos d - 1 and sin d by their Taylor series; for |d| <= 1/16 the first
// omitted terms are below 1e-18 (relative to 1).
inline void SmallAngleTrig(double d, double* cos_minus_one, double* sine) {
  const double d2 = d * d;
  *cos_minus_one =
      -d2 * (0.5 - d2 * (1.0 / 24 - d2 * (1.0 / 720 - d2 * (1.0 / 40320 - d2 * (1.0 / 3628800)))));
  *sine = d * (1.0 - d2 * (1.0 / 6 - d2 * (1.0 / 120 - d2 * (1.0 / 5040 - d2 * (1.0 / 362880)))));
}

}  // namespace

AngleTrig AngleTrig::Advanced(double d1, double d7) const {
  double cm1, s1, cm7, s7;
  SmallAngleTrig(d1, &cm1, &s1);
  SmallAngleTrig(d7, &cm7, &s7);
  // cos(a + d) = cos a + (cos a (cos d - 1) - sin a sin d), likewise sin.
  return {cos_phi1 + (cos_phi1 * cm1 - sin_phi1 * s1), sin_phi1 + (sin_phi1 * cm1 + cos_phi1 * s1),
          cos_phi7 + (cos_phi7 * cm7 - sin_phi7 * s7), sin_phi7 + (sin_phi7 * cm7 + cos_phi7 * s7)};
}

void EvaluateKinematics(const Parameters& p, const Eigen::Vector3d& q, const Eigen::Vector3d& qdot,
                        Kinematics* k, bool compute_angles) {
  EvaluateKinematics(p, q, qdot, AngleTrig::Of(q[0], q[2]), k, compute_angles);
}

void EvaluateKinematics(const Parameters& p, const Eigen::Vector3d& q, const Eigen::Vector3d& qdot,
                        const AngleTrig& trig, Kinematics* k, bool compute_angles) {
  const double phi1 = q[0], L1 = q[1], phi7 = q[2];
  const double phi1d = qdot[0], L1d = qdot[1], phi7d = qdot[2];
  const double c1 = trig.cos_phi1, s1 = trig.sin_phi1;
  const double c7 = trig.cos_phi7, s7 = trig.sin_phi7;
  const Vector2 u1(c1, s1), w1(-s1, c1);
  k->e = Vector2(-s7, c7);
  k->n = Vector2(c7, s7);

  // O2 = L1 u1: dO2/dq = [L1 w1, u1, 0]; Jdot qdot = 2 L1d phi1d w1 - L1 phi1d^2 u1.
  const Vector2 o2 = L1 * u1;
  const Vector2 o2_acc_bias = 2.0 * L1d * phi1d * w1 - L1 * phi1d * phi1d * u1;
  const Vector2 o2_vel = L1 * phi1d * w1 + L1d * u1;

  LinkKinematics& k1 = k->links[0];
  k1.u = u1;
  k1.w = w1;
  k1.length = L1;
  k1.angle = phi1;
  k1.length_rate = L1d;
  k1.angle_rate = phi1d;
  k1.d_length = RowVector3(0.0, 1.0, 0.0);
  k1.d_angle = RowVector3(1.0, 0.0, 0.0);
  k1.length_acc_bias = 0.0;
  k1.angle_acc_bias = 0.0;
  k->plate_hinges[0] = o2;

  // Links 2, 3: r = O2 + a e - O_ground with a = b1 or b1 + b2 (eqs 1-4).
  // dr/dq = [L1 w1, u1, -a n]; Jdot qdot = o2_acc_bias - a phi7d^2 e.
  k1.inverse_length = 1.0 / L1;
  // Written on scalars (Eigen on 2-vectors was mostly shuffles).
  const double ex = -s7, ey = c7, nx = c7, ny = s7;
  for (int i = 1; i < 3; ++i) {
    const double a = (i == 1) ? p.b1 : p.b1 + p.b2;  // O3 = (0, b1), O5 = (0, b1 + b2)
    const double hx = o2.x() + a * ex, hy = o2.y() + a * ey;
    k->plate_hinges[i] = Vector2(hx, hy);
    const double rx = hx, ry = hy - a;
    const double rdx = o2_vel.x() - a * phi7d * nx, rdy = o2_vel.y() - a * phi7d * ny;
    const double a_phi7d2 = a * phi7d * phi7d;
    const double rbx = o2_acc_bias.x() - a_phi7d2 * ex, rby = o2_acc_bias.y() - a_phi7d2 * ey;
    LinkKinematics& lk = k->links[static_cast<size_t>(i)];
    // One square root and one division per link: everything below
    // multiplies by 1/L (the chain of divisions was the latency here).
    const double length = std::sqrt(rx * rx + ry * ry);
    const double inv_l = 1.0 / length;
    const double ux = rx * inv_l, uy = ry * inv_l, wx = -uy, wy = ux;
    lk.length = length;
    lk.inverse_length = inv_l;
    lk.u = Vector2(ux, uy);
    lk.w = Vector2(wx, wy);
    lk.angle = compute_angles ? std::atan2(ry, rx) : 0.0;
    const double length_rate = ux * rdx + uy * rdy;
    const double angle_rate = (wx * rdx + wy * rdy) * inv_l;
    lk.length_rate = length_rate;
    lk.angle_rate = angle_rate;
    // Columns of dr/dq = [L1 w1, u1, -a n] projected on u and w.
    const double uw1 = ux * w1.x() + uy * w1.y(), uu1 = ux * c1 + uy * s1, un = ux * nx + uy * ny;
    const double ww1 = wx * w1.x() + wy * w1.y(), wu1 = wx * c1 + wy * s1, wn = wx * nx + wy * ny;
    lk.d_length = RowVector3(L1 * uw1, uu1, -a * un);
    lk.d_angle = RowVector3(L1 * ww1 * inv_l, wu1 * inv_l, -a * wn * inv_l);
    // r = L u: rddot = (Lddot - L phid^2) u + (L phiddot + 2 Ld phid) w.
    lk.length_acc_bias = (ux * rbx + uy * rby) + length * angle_rate * angle_rate;
    lk.angle_acc_bias = ((wx * rbx + wy * rby) - 2.0 * length_rate * angle_rate) * inv_l;
  }

  // S4 = O2 + b3 e + b4 n (eqs 5, 7): dS4/dphi7 = -b3 n + b4 e.
  const Vector2 d_s4_dphi7 = -p.b3 * k->n + p.b4 * k->e;
  k->plate_com = o2 + p.b3 * k->e + p.b4 * k->n;
  k->plate_com_jacobian.col(0) = L1 * w1;
  k->plate_com_jacobian.col(1) = u1;
  k->plate_com_jacobian.col(2) = d_s4_dphi7;
  k->plate_com_velocity = o2_vel + phi7d * d_s4_dphi7;
  k->plate_com_acc_bias = o2_acc_bias - phi7d * phi7d * (p.b3 * k->e + p.b4 * k->n);

  const double phi3d = k->links[1].angle_rate, phi5d = k->links[2].angle_rate;
  k->theta_rate << phi1d, phi1d - phi7d, phi3d, phi3d - phi7d, phi5d, phi5d - phi7d;
  if (compute_angles) {
    const double phi3 = k->links[1].angle, phi5 = k->links[2].angle;
    k->theta << phi1, phi1 - phi7, phi3, phi3 - phi7, phi5, phi5 - phi7;
  } else {
    k->theta.setZero();
  }
}

}  // namespace swingplate
