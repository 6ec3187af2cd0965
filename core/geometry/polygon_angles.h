// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Interior angles of a counter-clockwise polygon given as a vector of points, and the tolerance
/// that decides when a vertex is flat (the Steiner points that link paths put on straight chords).
#include <algorithm>
#include <vector>

#include "core/geometry/pi.h"
#include "core/geometry/vec2.h"

namespace morphkit {

/// A vertex whose interior angle is within this many radians of pi is flat (neither convex nor
/// reflex). Chord points computed in floating point deviate by ~1e-16; real corners are far larger.
constexpr double kFlatAngleTolerance = 1e-9;

/// Interior angle in (0, 2 pi) at vertex i of the counter-clockwise polygon `poly`.
inline double interior_angle(const std::vector<Vec2>& poly, int i) {
  const int n = static_cast<int>(poly.size());
  const Vec2& v = poly[i];
  return ccw_angle(poly[(i + 1) % n] - v, poly[(i + n - 1) % n] - v);
}

inline bool is_reflex_angle(double angle) { return angle > kPi + kFlatAngleTolerance; }
inline bool is_flat_angle(double angle) { return std::abs(angle - kPi) <= kFlatAngleTolerance; }

/// Smallest of the two angles into which direction d (pointing into the polygon) splits the
/// interior angle at vertex v of the counter-clockwise polygon `poly`.
inline double split_angle(const std::vector<Vec2>& poly, int v, const Vec2& d) {
  const int n = static_cast<int>(poly.size());
  const Vec2 next = poly[(v + 1) % n] - poly[v];
  const Vec2 prev = poly[(v + n - 1) % n] - poly[v];
  return std::min(ccw_angle(next, d), ccw_angle(d, prev));
}

}  // namespace morphkit
