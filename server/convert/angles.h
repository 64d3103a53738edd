// Angles (internal to server/convert): the API speaks degrees (`_deg` fields),
// the solver radians. Both directions use the one constant pi/180 with a single
// rounding each (multiply, divide), so that for every radian value produced from
// degrees, RadiansToDegrees followed by DegreesToRadians returns it bit for bit
// (what makes ResolveScenario(ToMessage(s)) == s hold exactly).
//
// Thread safety: pure functions.
#pragma once

namespace swingplate::convert {

inline constexpr double kRadiansPerDegree = 3.14159265358979323846 / 180.0;

inline double DegreesToRadians(double degrees) { return degrees * kRadiansPerDegree; }
inline double RadiansToDegrees(double radians) { return radians / kRadiansPerDegree; }

}  // namespace swingplate::convert
