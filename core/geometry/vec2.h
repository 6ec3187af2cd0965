// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Small inline helpers on 2D vectors shared by the triangulation code.
#include <Eigen/Core>
#include <cmath>

#include "core/geometry/pi.h"

namespace morphkit {

using Vec2 = Eigen::Vector2d;

/// z component of the cross product a x b (positive when b is counter-clockwise of a).
inline double cross2(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

/// Twice the signed area of triangle (a, b, c); positive when counter-clockwise.
inline double orient2(const Vec2& a, const Vec2& b, const Vec2& c) { return cross2(b - a, c - a); }

/// Counter-clockwise angle in [0, 2 pi) that turns direction a onto direction b.
inline double ccw_angle(const Vec2& a, const Vec2& b) {
  double t = std::atan2(cross2(a, b), a.dot(b));
  if (t < 0) t += 2.0 * kPi;
  return t;
}

/// Unsigned angle in [0, pi] between directions a and b.
inline double angle_between(const Vec2& a, const Vec2& b) {
  return std::atan2(std::abs(cross2(a, b)), a.dot(b));
}

}  // namespace morphkit
