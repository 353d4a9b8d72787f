/** @file
 * Units. rampart works in SI: metres, radians, seconds, kilograms. Quantities carry their unit in
 * their name (height_m, yaw_rad) or doc comment; these helpers and literals convert at the
 * boundaries (files, flags, messages) so the core never sees millimetres or degrees.
 */
#pragma once

#include <numbers>

namespace rampart {

inline constexpr double DegToRad(double deg) { return deg * std::numbers::pi / 180.0; }
inline constexpr double RadToDeg(double rad) { return rad * 180.0 / std::numbers::pi; }
inline constexpr double MmToM(double mm) { return mm * 1e-3; }

namespace literals {
/** 80_mm == 0.08 (metres). */
inline constexpr double operator""_mm(long double v) { return static_cast<double>(v) * 1e-3; }
inline constexpr double operator""_mm(unsigned long long v) {
  return static_cast<double>(v) * 1e-3;
}
inline constexpr double operator""_cm(long double v) { return static_cast<double>(v) * 1e-2; }
inline constexpr double operator""_cm(unsigned long long v) {
  return static_cast<double>(v) * 1e-2;
}
inline constexpr double operator""_m(long double v) { return static_cast<double>(v); }
inline constexpr double operator""_m(unsigned long long v) { return static_cast<double>(v); }
/** 45_deg == pi/4 (radians). */
inline constexpr double operator""_deg(long double v) { return DegToRad(static_cast<double>(v)); }
inline constexpr double operator""_deg(unsigned long long v) {
  return DegToRad(static_cast<double>(v));
}
}  // namespace literals

}  // namespace rampart
