// Angles (internal to server/convert): the API speaks degrees (`_deg` fields),
// the solver radians. DegreesToRadians is one multiplication by pi/180.
// RadiansToDegrees returns the degree value rounded to 15 (else 16) significant
// digits when DegreesToRadians maps it back to the same radians (so -30 deg
// stays -30, not -29.999999999999996), else the correctly rounded quotient.
// Hence for every radian value produced from degrees the round trip is exact,
// bit for bit (what makes ResolveScenario(ToMessage(s)) == s hold).
//
// Thread safety: pure functions.
#pragma once

namespace swingplate::convert {

inline constexpr double kRadiansPerDegree = 3.14159265358979323846 / 180.0;

inline double DegreesToRadians(double degrees) { return degrees * kRadiansPerDegree; }
double RadiansToDegrees(double radians);

}  // namespace swingplate::convert
