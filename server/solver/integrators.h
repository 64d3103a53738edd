// Integrators over the State/derivative interface of equations_of_motion.h:
// classical RK4 (the paper, fixed step h; each of the four stages solves the
// friction system) and the Dormand-Prince 5(4) embedded pair with error
// control. Both are templates over an evaluator `bool f(const State& y,
// State* dydt, bool sample_point)` so the model never knows which integrator
// runs it; `sample_point` is true only for the evaluation at the step's end
// point, whose result becomes the next sample (and the next step's k1).
//
// Plus quintic Hermite interpolation between two step points (positions,
// velocities and accelerations at both ends), used to locate phi1dot = 0.
//
// Thread safety: pure functions.
#pragma once

#include <algorithm>
#include <cmath>

#include "solver/equations_of_motion.h"

namespace swingplate {

// y1 = y0 + h/6 (k1 + 2 k2 + 2 k3 + k4); on success k_end = f(y1).
template <typename F>
bool RungeKutta4Step(F& f, double h, const State& y0, const State& k1, State* y1, State* k_end) {
  State k2, k3, k4, tmp;
  tmp = y0 + (0.5 * h) * k1;
  if (!f(tmp, &k2, false)) return false;
  tmp = y0 + (0.5 * h) * k2;
  if (!f(tmp, &k3, false)) return false;
  tmp = y0 + h * k3;
  if (!f(tmp, &k4, false)) return false;
  *y1 = y0 + (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  return f(*y1, k_end, true);
}

// One Dormand-Prince 5(4) attempt (FSAL: k1 = f(y0) given, k_end = f(y1) = k7).
// Returns false if an evaluation failed; otherwise `error_norm` is the scaled
// RMS error estimate of the mechanical states (accept if <= 1).
template <typename F>
bool DormandPrinceStep(F& f, double h, const State& y0, const State& k1, double rtol, double atol,
                       State* y1, State* k_end, double* error_norm) {
  State k2, k3, k4, k5, k6, tmp;
  tmp = y0 + h * (1.0 / 5.0) * k1;
  if (!f(tmp, &k2, false)) return false;
  tmp = y0 + h * ((3.0 / 40.0) * k1 + (9.0 / 40.0) * k2);
  if (!f(tmp, &k3, false)) return false;
  tmp = y0 + h * ((44.0 / 45.0) * k1 - (56.0 / 15.0) * k2 + (32.0 / 9.0) * k3);
  if (!f(tmp, &k4, false)) return false;
  tmp = y0 + h * ((19372.0 / 6561.0) * k1 - (25360.0 / 2187.0) * k2 + (64448.0 / 6561.0) * k3 -
                  (212.0 / 729.0) * k4);
  if (!f(tmp, &k5, false)) return false;
  tmp = y0 + h * ((9017.0 / 3168.0) * k1 - (355.0 / 33.0) * k2 + (46732.0 / 5247.0) * k3 +
                  (49.0 / 176.0) * k4 - (5103.0 / 18656.0) * k5);
  if (!f(tmp, &k6, false)) return false;
  *y1 = y0 + h * ((35.0 / 384.0) * k1 + (500.0 / 1113.0) * k3 + (125.0 / 192.0) * k4 -
                  (2187.0 / 6784.0) * k5 + (11.0 / 84.0) * k6);
  if (!f(*y1, k_end, true)) return false;
  const State err = h * ((71.0 / 57600.0) * k1 - (71.0 / 16695.0) * k3 + (71.0 / 1920.0) * k4 -
                         (17253.0 / 339200.0) * k5 + (22.0 / 525.0) * k6 - (1.0 / 40.0) * (*k_end));
  double sum = 0.0;
  for (int i = 0; i < 6; ++i) {
    const double scale = atol + rtol * std::max(std::abs(y0[i]), std::abs((*y1)[i]));
    sum += (err[i] / scale) * (err[i] / scale);
  }
  *error_norm = std::sqrt(sum / 6.0);
  return true;
}

// Quintic Hermite interpolant on [t0, t0 + h] of a coordinate with values x,
// rates v and accelerations a at both ends; theta in [0, 1].
struct QuinticHermite {
  double h, x0, v0, a0, x1, v1, a1;
  double Value(double theta) const;
  double Rate(double theta) const;
  // The theta in [0, 1] where Rate changes sign (bisection; Rate(0), Rate(1)
  // must have opposite signs or Rate(1) == 0).
  double RateRoot() const;
};

}  // namespace swingplate
