// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Line-segment field warping (Beier and Neely 1992; thesis 4.1.1, eqs. 4.1-4.3).
#include <Eigen/Core>

#include "core/geometry/polygon.h"

namespace morphkit {

/// The weight of a segment pair for a point at distance `dist` from a segment of length `len`:
/// (len^p / (a + dist))^b (thesis eq. 4.3).
struct BeierNeelyOptions {
  double a =
      1.0;  ///< > 0, pixels: smoothness near a line (small a: exact on the lines). Default 1.
  double b = 2.0;  ///< >= 0: how fast influence falls off with distance (0.5..2 usual). Default 2.
  double p = 0.5;  ///< >= 0: weight of longer lines (0 none, 1 proportional). Default 0.5.
};

/// Maps points of a `from` frame to a `to` frame through S pairs of directed segments: each pair
/// k gives the point with the same coordinates (u along, v across, eqs. 4.1-4.2) relative to
/// segment k of `to` as x has relative to segment k of `from`; the result is their weighted
/// average. For backward mapping, `from` holds the segments of the output frame and `to` those of
/// the image sampled. Equal frames give the identity; frames that differ by one rigid motion map
/// every point by exactly that motion. v is in pixels, not relative to the segment length: a
/// scaled segment stretches along itself only (as in Beier and Neely's paper).
class LineSegmentWarp {
public:
  /// @param from, to  2S by 2 (S >= 1): segment k runs from row 2k (P) to row 2k + 1 (Q), pixels.
  /// @throws InvalidInput for an odd or different row count, no segment, a non-finite
  ///   coordinate, a segment of (near) zero length in either frame, or bad options.
  LineSegmentWarp(Points2 from, Points2 to, BeierNeelyOptions options = {});

  /// The point of the `to` frame for point x of the `from` frame.
  Eigen::Vector2d map(const Eigen::Vector2d& x) const;

  int segments() const { return static_cast<int>(from_.rows() / 2); }

private:
  Points2 from_, to_;
  BeierNeelyOptions options_;
};

}  // namespace morphkit
