#pragma once
/// @file
/// Mathematical constants, each defined once for the whole project. (`M_PI` is POSIX, not
/// standard C++; Eigen's `EIGEN_PI` is a long double, which would widen the arithmetic it
/// enters.)

namespace cfplan {

/// π, the double nearest to it (the value of POSIX `M_PI`).
inline constexpr double kPi = 3.14159265358979323846;

}  // namespace cfplan
