// Constants and unit conversions shared by every layer. Quantities are SI inside the code (m,
// rad, s, kg); centimetres and degrees appear only in text for people and prompts.
#pragma once

#include <string>

namespace kecra {

inline constexpr double kPi = 3.14159265358979323846;

// Radians to degrees.
constexpr double Degrees(double radians) { return radians * 180.0 / kPi; }
// Degrees to radians.
constexpr double Radians(double degrees) { return degrees * kPi / 180.0; }

// `value` with `decimals` decimals: Fixed(0.8149, 2) → "0.81".
std::string Fixed(double value, int decimals);
// A length in metres written in centimetres with one decimal and no unit: 0.0312 → "3.1".
std::string Cm(double metres);
// An angle in radians written in degrees with `decimals` decimals and no unit: π/4 → "45.0".
std::string Deg(double radians, int decimals = 1);

}  // namespace kecra
