#include "solver/dynamics.h"

#include <Eigen/LU>

namespace swingplate {
namespace {

inline double Cross(const Vector2& a, const Vector2& b) { return a.x() * b.y() - a.y() * b.x(); }

// Moment of inertia of link k about its ground hinge.
inline double HingeInertia(const LinkParameters& l) {
  return l.inertia + l.mass * l.com_distance * l.com_distance;
}

}  // namespace

Eigen::Matrix<double, 6, 3> HingeAngleJacobian(const Kinematics& k) {
  Eigen::Matrix<double, 6, 3> j;
  const RowVector3 e3(0.0, 0.0, 1.0);
  for (int i = 0; i < 3; ++i) {
    j.row(2 * i) = k.links[static_cast<size_t>(i)].d_angle;
    j.row(2 * i + 1) = k.links[static_cast<size_t>(i)].d_angle - e3;
  }
  return j;
}

Eigen::Vector3d MemberForces(const Parameters& p, const Kinematics& k) {
  Eigen::Vector3d n;
  for (int i = 0; i < 3; ++i) {
    const LinkParameters& l = p.links[static_cast<size_t>(i)];
    const LinkKinematics& lk = k.links[static_cast<size_t>(i)];
    n[i] = l.stiffness * (lk.length - l.length) + l.viscosity * lk.length_rate;  // eq 12
  }
  return n;
}

// The hot path (one call per evaluation) is written on scalars: with Eigen
// expressions on 2- and 3-vectors most instructions were shuffles and
// stack round trips, not arithmetic.
Eigen::Matrix3d MassMatrix(const Parameters& p, const Kinematics& k) {
  // A = m4 J_S4^T J_S4 + J4 e3 e3^T + sum_k io_k dphi_k^T dphi_k (symmetric).
  const Matrix23& j = k.plate_com_jacobian;
  const double m4 = p.plate_mass;
  double a00 = m4 * (j(0, 0) * j(0, 0) + j(1, 0) * j(1, 0));
  double a01 = m4 * (j(0, 0) * j(0, 1) + j(1, 0) * j(1, 1));
  double a02 = m4 * (j(0, 0) * j(0, 2) + j(1, 0) * j(1, 2));
  double a11 = m4 * (j(0, 1) * j(0, 1) + j(1, 1) * j(1, 1));
  double a12 = m4 * (j(0, 1) * j(0, 2) + j(1, 1) * j(1, 2));
  double a22 = m4 * (j(0, 2) * j(0, 2) + j(1, 2) * j(1, 2)) + p.plate_inertia;
  for (int i = 0; i < 3; ++i) {
    const RowVector3& d = k.links[static_cast<size_t>(i)].d_angle;
    const double io = HingeInertia(p.links[static_cast<size_t>(i)]);
    const double d0 = io * d[0], d1 = io * d[1], d2 = io * d[2];
    a00 += d0 * d[0];
    a01 += d0 * d[1];
    a02 += d0 * d[2];
    a11 += d1 * d[1];
    a12 += d1 * d[2];
    a22 += d2 * d[2];
  }
  Eigen::Matrix3d a;
  a << a00, a01, a02, a01, a11, a12, a02, a12, a22;
  return a;
}

Eigen::Vector3d GeneralizedForces(const Parameters& p, const Kinematics& k) {
  const Matrix23& j = k.plate_com_jacobian;
  // Plate: J_S4^T (m4 g ex - m4 a_bias).
  const double fx = p.plate_mass * (p.gravity - k.plate_com_acc_bias.x());
  const double fy = -p.plate_mass * k.plate_com_acc_bias.y();
  double f0 = j(0, 0) * fx + j(1, 0) * fy, f1 = j(0, 1) * fx + j(1, 1) * fy,
         f2 = j(0, 2) * fx + j(1, 2) * fy;
  for (int i = 0; i < 3; ++i) {
    const LinkParameters& l = p.links[static_cast<size_t>(i)];
    const LinkKinematics& lk = k.links[static_cast<size_t>(i)];
    // Link turning about its ground hinge: inertia term, gravity moment
    // -m g d sin(phi) (sin phi = u.y), and the member force (eq 12) along dL.
    const double moment =
        -HingeInertia(l) * lk.angle_acc_bias - l.mass * p.gravity * l.com_distance * lk.u.y();
    const double n = l.stiffness * (lk.length - l.length) + l.viscosity * lk.length_rate;
    f0 += moment * lk.d_angle[0] - n * lk.d_length[0];
    f1 += moment * lk.d_angle[1] - n * lk.d_length[1];
    f2 += moment * lk.d_angle[2] - n * lk.d_length[2];
  }
  return Eigen::Vector3d(f0, f1, f2);
}

void LagrangeLoads(const Parameters& p, const Kinematics& k, AffineLoads* out) {
  const Eigen::Matrix3d a = MassMatrix(p, k);
  const Eigen::Vector3d f = GeneralizedForces(p, k);
  // A is 3x3 symmetric positive definite and well conditioned (its scale is
  // set by m4 and J4); the closed-form (cofactor) inverse is exact to
  // round-off and far cheaper than a factorization with six right-hand sides.
  const double c00 = a(1, 1) * a(2, 2) - a(1, 2) * a(1, 2);
  const double c01 = a(0, 2) * a(1, 2) - a(0, 1) * a(2, 2);
  const double c02 = a(0, 1) * a(1, 2) - a(0, 2) * a(1, 1);
  const double inv_det = 1.0 / (a(0, 0) * c00 + a(0, 1) * c01 + a(0, 2) * c02);
  const double c11 = a(0, 0) * a(2, 2) - a(0, 2) * a(0, 2);
  const double c12 = a(0, 1) * a(0, 2) - a(0, 0) * a(1, 2);
  const double c22 = a(0, 0) * a(1, 1) - a(0, 1) * a(0, 1);
  Eigen::Matrix3d a_inv;
  a_inv << c00, c01, c02, c01, c11, c12, c02, c12, c22;
  a_inv *= inv_det;
  // qddot = A^-1 (F - Jtheta^T M)   (eqs 9, 10, 13)
  out->qddot0.noalias() = a_inv * f;
  // Columns of Jtheta^T are dphi_k^T and dphi_k^T - e3 (eq 10), so
  // Lambda = -A^-1 Jtheta^T needs three products, not six.
  Eigen::Matrix3d d_angle;  // rows dphi_k/dq
  for (int i = 0; i < 3; ++i) d_angle.row(i) = k.links[static_cast<size_t>(i)].d_angle;
  const Eigen::Matrix3d lambda3 = -(a_inv * d_angle.transpose());
  for (int i = 0; i < 3; ++i) {
    out->qddot_gain.col(2 * i) = lambda3.col(i);
    out->qddot_gain.col(2 * i + 1) = lambda3.col(i) + a_inv.col(2);
  }
  // Influence of M on the link angular accelerations: phiddot_k = phidd0_k + P_k M,
  // P = dphi Lambda, whose columns pair up like Lambda's: 3x3 products, not 3x6.
  const Eigen::Matrix3d p_link = d_angle * lambda3;
  const Eigen::Vector3d p_plate = d_angle * a_inv.col(2);
  const Eigen::Vector3d phidd0 = d_angle * out->qddot0;

  // Each link's moment balance about its ground hinge (eq 14 via the link's
  // equilibrium):  io phiddot = -m g d sin(phi) + L T_2k - M_{2k-1} - M_{2k},
  // and its force balance  m a_S = F_ground + N u + T w + m g ex.
  // In the force layout link k owns the four rows (N_g, T_g, N_p, T_p) of its
  // ground and plate hinges, and every column of G restricted to them is
  //   coef_k * P_k[col]  (+ e_k for the link's own two torques),
  // with coef_k = (w_y (md - io/L), w_x (md - io/L), 0, io/L) and
  // e_k = (-w_y, -w_x, 0, 1) / L: four-wide products, no dense 12x3x6 one.
  for (int i = 0; i < 3; ++i) {
    const LinkParameters& l = p.links[static_cast<size_t>(i)];
    const LinkKinematics& lk = k.links[static_cast<size_t>(i)];
    const double io = HingeInertia(l), md = l.mass * l.com_distance, inv_l = lk.inverse_length;
    const double c_t = io * inv_l;
    const double n = l.stiffness * (lk.length - l.length) + l.viscosity * lk.length_rate;  // eq 12
    const Eigen::Vector4d coef(lk.w.y() * (md - c_t), lk.w.x() * (md - c_t), 0.0, c_t);
    const Eigen::Vector4d direct = Eigen::Vector4d(-lk.w.y(), -lk.w.x(), 0.0, 1.0) * inv_l;
    const double phidd = phidd0[i] + lk.angle_acc_bias;
    const double t0 = (io * phidd + l.mass * p.gravity * l.com_distance * lk.u.y()) * inv_l;
    const double centripetal = lk.angle_rate * lk.angle_rate;
    const double fg0x = md * (phidd * lk.w.x() - centripetal * lk.u.x()) - n * lk.u.x() -
                        t0 * lk.w.x() - l.mass * p.gravity;
    const double fg0y =
        md * (phidd * lk.w.y() - centripetal * lk.u.y()) - n * lk.u.y() - t0 * lk.w.y();
    out->force0.segment<4>(4 * i) = Eigen::Vector4d(fg0y, fg0x, n, t0);
    const Eigen::Vector4d plate_part = coef * p_plate[i];
    for (int m = 0; m < 3; ++m) {
      Eigen::Vector4d column = coef * p_link(i, m);
      if (m == i) column += direct;
      out->force_gain.block<4, 1>(4 * i, 2 * m) = column;
      out->force_gain.block<4, 1>(4 * i, 2 * m + 1) = column + plate_part;
    }
  }
}

void NewtonEulerLoads(const Parameters& p, const Kinematics& k, AffineLoads* out) {
  // Unknowns z = (qddot(3), T2, T4, T6, Fg1x, Fg1y, Fg2x, Fg2y, Fg3x, Fg3y).
  Eigen::Matrix<double, 12, 12> a = Eigen::Matrix<double, 12, 12>::Zero();
  Eigen::Matrix<double, 12, 7> b =
      Eigen::Matrix<double, 12, 7>::Zero();  // col 0: constant, 1..6: per M_j
  const Eigen::Vector3d n = MemberForces(p, k);
  for (int i = 0; i < 3; ++i) {
    const LinkParameters& l = p.links[static_cast<size_t>(i)];
    const LinkKinematics& lk = k.links[static_cast<size_t>(i)];
    const int row = 3 * i, t_col = 3 + i, fg_col = 6 + 2 * i;
    const double md = l.mass * l.com_distance;
    // a_S = d (phiddot w - phid^2 u), phiddot = dphi qddot + bias.
    const Vector2 acc_bias = md * (lk.angle_acc_bias * lk.w - lk.angle_rate * lk.angle_rate * lk.u);
    // m a_S - Fg - T w = m g ex + N u  (x and y rows)
    for (int c = 0; c < 2; ++c) {
      a.block<1, 3>(row + c, 0) = md * lk.w[c] * lk.d_angle;
      a(row + c, t_col) = -lk.w[c];
      a(row + c, fg_col + c) = -1.0;
      b(row + c, 0) = (c == 0 ? l.mass * p.gravity : 0.0) + n[i] * lk.u[c] - acc_bias[c];
    }
    // Moment about S_k: J phiddot = (-d u) x Fg + ((L - d) u) x (N u + T w) - M_{2k-1} - M_{2k}.
    a.block<1, 3>(row + 2, 0) = l.inertia * lk.d_angle;
    a(row + 2, fg_col + 0) = -l.com_distance * lk.u.y();  // -(-d)(u_y Fg_x) sign from cross product
    a(row + 2, fg_col + 1) = l.com_distance * lk.u.x();
    a(row + 2, t_col) = -(lk.length - l.com_distance);
    b(row + 2, 0) = -l.inertia * lk.angle_acc_bias;
    b(row + 2, 1 + 2 * i) = -1.0;
    b(row + 2, 2 + 2 * i) = -1.0;
  }
  // Plate: m4 a_S4 = -sum F_pk + m4 g ex; J4 phi7dd = sum (O_pk - S4) x (-F_pk) + sum M_2k.
  const int row = 9;
  for (int c = 0; c < 2; ++c) {
    a.block<1, 3>(row + c, 0) = p.plate_mass * k.plate_com_jacobian.row(c);
    b(row + c, 0) =
        (c == 0 ? p.plate_mass * p.gravity : 0.0) - p.plate_mass * k.plate_com_acc_bias[c];
  }
  a(row + 2, 2) = p.plate_inertia;
  for (int i = 0; i < 3; ++i) {
    const LinkKinematics& lk = k.links[static_cast<size_t>(i)];
    const Vector2 arm = k.plate_hinges[i] - k.plate_com;
    for (int c = 0; c < 2; ++c) {
      a(row + c, 3 + i) = lk.w[c];
      b(row + c, 0) -= n[i] * lk.u[c];
    }
    a(row + 2, 3 + i) = Cross(arm, lk.w);
    b(row + 2, 0) -= n[i] * Cross(arm, lk.u);
    b(row + 2, 2 + 2 * i) = 1.0;
  }
  const Eigen::Matrix<double, 12, 7> z = a.fullPivLu().solve(b);
  out->qddot0 = z.block<3, 1>(0, 0);
  out->qddot_gain = z.block<3, 6>(0, 1);
  for (int i = 0; i < 3; ++i) {
    const int jg = 2 * i + 1, jp = 2 * i + 2;
    out->force0[ForceIndexN(jp)] = n[i];
    out->force_gain.row(ForceIndexN(jp)).setZero();
    out->force0[ForceIndexT(jp)] = z(3 + i, 0);
    out->force_gain.row(ForceIndexT(jp)) = z.block<1, 6>(3 + i, 1);
    out->force0[ForceIndexT(jg)] = z(6 + 2 * i, 0);
    out->force_gain.row(ForceIndexT(jg)) = z.block<1, 6>(6 + 2 * i, 1);
    out->force0[ForceIndexN(jg)] = z(7 + 2 * i, 0);
    out->force_gain.row(ForceIndexN(jg)) = z.block<1, 6>(7 + 2 * i, 1);
  }
}

double KineticEnergy(const Parameters& p, const Kinematics& k, const Eigen::Vector3d& qdot) {
  double t = 0.5 * p.plate_mass * k.plate_com_velocity.squaredNorm() +
             0.5 * p.plate_inertia * qdot[2] * qdot[2];
  for (int i = 0; i < 3; ++i) {
    const double w = k.links[static_cast<size_t>(i)].angle_rate;
    t += 0.5 * HingeInertia(p.links[static_cast<size_t>(i)]) * w * w;
  }
  return t;
}

double PotentialEnergy(const Parameters& p, const Kinematics& k) {
  double v = -p.gravity * p.plate_mass * k.plate_com.x();
  for (int i = 0; i < 3; ++i) {
    const LinkParameters& l = p.links[static_cast<size_t>(i)];
    const LinkKinematics& lk = k.links[static_cast<size_t>(i)];
    const double s = lk.length - l.length;
    v += -p.gravity * l.mass * l.com_distance * lk.u.x() + 0.5 * l.stiffness * s * s;
  }
  return v;
}

double FrictionPower(const Kinematics& k, const Vector6& torques) {
  return torques.dot(k.theta_rate);
}

double DampingPower(const Parameters& p, const Kinematics& k) {
  double w = 0.0;
  for (int i = 0; i < 3; ++i) {
    const double sd = k.links[static_cast<size_t>(i)].length_rate;
    w += p.links[static_cast<size_t>(i)].viscosity * sd * sd;
  }
  return w;
}

}  // namespace swingplate
