#include "service/axis_spacing.h"

#include <cmath>

namespace swingplate::service {
namespace {

double Fraction(uint64_t count, uint64_t j) {
  return count <= 1 ? 0.0 : static_cast<double>(j) / static_cast<double>(count - 1);
}

}  // namespace

double LinearSpacingValue(double start, double stop, uint64_t count, uint64_t j) {
  if (count > 1 && j == count - 1) return stop;  // inclusive, exactly
  return start + Fraction(count, j) * (stop - start);
}

double LogSpacingValue(double start, double stop, uint64_t count, uint64_t j) {
  if (count > 1 && j == count - 1) return stop;
  return start * std::pow(stop / start, Fraction(count, j));
}

}  // namespace swingplate::service
