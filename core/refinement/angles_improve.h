// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <vector>

namespace morphkit {

/// Angle differences below this (degrees) count as ties in angles_improve(), so that rounding
/// cannot make two operations undo each other forever.
inline constexpr double kAngleTie = 1e-9;

/// The acceptance rule of the angle-guarded refinement operations: whether the angles `after`
/// (degrees, any order) beat `before` (the same count). Both sorted ascending, the smallest of
/// `after` must not be below the smallest of `before` at all (compared exactly); then the first
/// pair that differs by more than kAngleTie decides. Empty or unequal lengths give false.
bool angles_improve(std::vector<double> after, std::vector<double> before);

}  // namespace morphkit
