// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The one pi constant of the code base (M_PI is POSIX, not C++17).

namespace morphkit {

/// pi rounded to the nearest double (equal to M_PI and std::acos(-1.0)).
constexpr double kPi = 3.14159265358979323846;
constexpr double kDegrees = 180.0 / kPi;  ///< degrees per radian

}  // namespace morphkit
