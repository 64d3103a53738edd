#include "convert/angles.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace swingplate::convert {

double RadiansToDegrees(double radians) {
  const double degrees = radians / kRadiansPerDegree;
  if (!std::isfinite(degrees)) return degrees;
  // 15 and 16 significant digits cover the degree values people type; 17
  // digits reproduce `degrees` itself.
  for (int digits = 15; digits <= 16; ++digits) {
    char text[40];
    std::snprintf(text, sizeof text, "%.*g", digits, degrees);
    const double candidate = std::strtod(text, nullptr);
    if (DegreesToRadians(candidate) == radians) return candidate;
  }
  return degrees;
}

}  // namespace swingplate::convert
