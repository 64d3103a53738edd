#include "solver/integrators.h"

namespace swingplate {

double QuinticHermite::Value(double s) const {
  const double s2 = s * s, s3 = s2 * s, s4 = s3 * s, s5 = s4 * s;
  const double h0 = 1 - 10 * s3 + 15 * s4 - 6 * s5;
  const double h1 = s - 6 * s3 + 8 * s4 - 3 * s5;
  const double h2 = 0.5 * (s2 - 3 * s3 + 3 * s4 - s5);
  const double h3 = 10 * s3 - 15 * s4 + 6 * s5;
  const double h4 = -4 * s3 + 7 * s4 - 3 * s5;
  const double h5 = 0.5 * (s3 - 2 * s4 + s5);
  return x0 * h0 + h * v0 * h1 + h * h * a0 * h2 + x1 * h3 + h * v1 * h4 + h * h * a1 * h5;
}

double QuinticHermite::Rate(double s) const {
  const double s2 = s * s, s3 = s2 * s, s4 = s3 * s;
  const double d0 = -30 * s2 + 60 * s3 - 30 * s4;
  const double d1 = 1 - 18 * s2 + 32 * s3 - 15 * s4;
  const double d2 = 0.5 * (2 * s - 9 * s2 + 12 * s3 - 5 * s4);
  const double d3 = -d0;
  const double d4 = -12 * s2 + 28 * s3 - 15 * s4;
  const double d5 = 0.5 * (3 * s2 - 8 * s3 + 5 * s4);
  return (x0 * d0 + x1 * d3) / h + v0 * d1 + h * a0 * d2 + v1 * d4 + h * a1 * d5;
}

double QuinticHermite::RateRoot() const {
  double lo = 0.0, hi = 1.0;
  const double sign_lo = Rate(0.0) > 0 ? 1.0 : -1.0;
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (Rate(mid) * sign_lo > 0) {
      lo = mid;
    } else {
      hi = mid;
    }
  }
  return 0.5 * (lo + hi);
}

}  // namespace swingplate
