// core: the project's mathematical constants and unit conversions, one definition each.
// Quantities are SI everywhere (m, kg, s, rad); degrees only at the edges (file formats, CLI).
#pragma once

namespace orangesim {

inline constexpr double kPi = 3.14159265358979323846;

inline constexpr double degreesToRadians(double degrees) { return degrees * kPi / 180.0; }
inline constexpr double radiansToDegrees(double radians) { return radians * 180.0 / kPi; }

}  // namespace orangesim
