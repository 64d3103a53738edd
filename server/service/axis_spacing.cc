#include "service/axis_spacing.h"

#include <array>
#include <cmath>
#include <cstddef>
#include <cstring>

// Built with -ffp-contract=off (server/service/CMakeLists.txt): the
// error-free transformations below need every + and * rounded on its own, and
// the result must not depend on -march.

namespace swingplate::service {
namespace {

// An exact sum of doubles as a nonoverlapping expansion, smallest component
// first (Shewchuk, "Adaptive precision floating-point arithmetic", 1997:
// Grow-Expansion with zero elimination); its sign is its largest component's.
class Expansion {
 public:
  void Add(double b) {
    size_t kept = 0;
    for (size_t i = 0; i < n_; ++i) {
      const double s = b + c_[i];  // TwoSum (Knuth): b + c = s + e exactly
      const double bb = s - b;
      const double e = (b - (s - bb)) + (c_[i] - bb);
      b = s;
      if (e != 0) c_[kept++] = e;
    }
    if (b != 0) c_[kept++] = b;  // a cancelled top leaves the smaller components
    n_ = kept;
  }
  // + a k exactly, for an integer 0 <= k < 2^53: the product's rounding error
  // is a multiple of a's ulp, below 2^53 of them, so fma yields it exactly
  // (subnormal a included).
  void AddProduct(double a, double k) {
    const double p = a * k;
    Add(std::fma(a, k, -p));
    Add(p);
  }
  void Add(const Expansion& other) {
    for (size_t i = 0; i < other.n_; ++i) Add(other.c_[i]);
  }
  int Sign() const { return n_ == 0 ? 0 : (c_[n_ - 1] > 0) - (c_[n_ - 1] < 0); }
  double Approx() const {
    double sum = 0;
    for (size_t i = 0; i < n_; ++i) sum += c_[i];
    return sum;
  }

 private:
  std::array<double, 40> c_{};  // 4 product terms + 2 x 4 + 4 + 2 in SideOfMidpoint
  size_t n_ = 0;
};

// The sign of x - (v + w) / 2 where x = sum / m: of 2 sum - v m - w m.
int SideOfMidpoint(const Expansion& sum, double v, double w, double m) {
  Expansion d = sum;
  d.Add(sum);
  d.AddProduct(-v, m);
  d.AddProduct(-w, m);
  return d.Sign();
}

bool EvenMantissa(double v) {
  uint64_t bits;
  std::memcpy(&bits, &v, sizeof bits);
  return (bits & 1) == 0;
}

// round(sum / m), to nearest, ties to even, for sum whose magnitude leaves
// room for the doubling in SideOfMidpoint.
double RoundedQuotient(const Expansion& sum, double m) {
  double v = sum.Approx() / m;
  for (int i = 0; i < 2; ++i) {  // Newton steps on the exact residual
    Expansion residual = sum;
    residual.AddProduct(-v, m);
    v += residual.Approx() / m;
  }
  for (int i = 0; i < 8; ++i) {  // v is within an ulp or so: settle it
    const double up = std::nextafter(v, INFINITY), down = std::nextafter(v, -INFINITY);
    const int above = SideOfMidpoint(sum, v, up, m);
    const int below = SideOfMidpoint(sum, v, down, m);
    if (above > 0) {
      v = up;
    } else if (below < 0) {
      v = down;
    } else {
      if (above == 0 && !EvenMantissa(v)) return up;
      if (below == 0 && !EvenMantissa(v)) return down;
      return v;
    }
  }
  return v;
}

double Fraction(uint64_t count, uint64_t j) {
  return count <= 1 ? 0.0 : static_cast<double>(j) / static_cast<double>(count - 1);
}

}  // namespace

double LinearSpacingValue(double start, double stop, uint64_t count, uint64_t j) {
  if (count <= 1 || j == 0) return start;
  if (j >= count - 1) return stop;  // inclusive, exactly
  // x = (start (m - j) + stop j) / m, with m = count - 1 < 2^32 (exact doubles).
  // Beyond 2^960 the sums could overflow: scale by a power of two (exact
  // unless the other end falls below 2^-894).
  const bool huge = std::fmax(std::fabs(start), std::fabs(stop)) > 0x1p960;
  const double scale = huge ? 0x1p-128 : 1.0;
  const double m = static_cast<double>(count - 1);
  const double jd = static_cast<double>(j);
  Expansion sum;
  sum.AddProduct(start * scale, m - jd);
  sum.AddProduct(stop * scale, jd);
  return RoundedQuotient(sum, m) / scale;
}

double LogSpacingValue(double start, double stop, uint64_t count, uint64_t j) {
  if (count > 1 && j == count - 1) return stop;
  return start * std::pow(stop / start, Fraction(count, j));
}

}  // namespace swingplate::service
