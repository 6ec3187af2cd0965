// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Rigid interpolation through a keyframe sequence of K >= 2 shapes (issue 23).
#include <Eigen/Core>
#include <memory>
#include <vector>

#include "core/interpolation/arap_interpolator.h"
#include "core/triangulation/keyframe_mesh.h"

namespace morphkit {

enum class KeyframeInterpolation {
  smooth,     ///< one C1 spline per triangle of its angle and stretch through all keyframes
  piecewise,  ///< each segment the two-shape ArapInterpolator of its two keyframes
};

/// Options of KeyframeInterpolator; defaults are the arap-interp defaults.
struct KeyframeOptions {
  /// Per segment as for two shapes: method, rotation assignment, anchor and untangling.
  /// arap.rotation.turn_deg is every segment's turn unless turns_deg is given.
  ArapOptions arap;
  KeyframeInterpolation interpolation = KeyframeInterpolation::smooth;
  bool loop = false;  ///< a last segment from shape K - 1 back to shape 0
  /// Keyframe times in [0, 1], strictly increasing: K of them (K + 1 with loop, the last one
  /// for shape 0 again). Empty (default): evenly spaced, j / (count - 1).
  std::vector<double> times;
  /// Whole-shape turn of each segment in degrees (see RotationAssignmentOptions::turn_deg):
  /// empty (default) or one per segment (K - 1, or K with loop).
  std::vector<double> turns_deg;
};

/// Evaluates any t in [0, 1] of a morph through the shapes of a keyframe mesh; shape j at
/// keyframe time T_j exactly (bit for bit), the first shape before T_0, the last after the end.
/// Segment s goes from shape s to shape s + 1 (to shape 0 for the loop's last). The rotation
/// angle of triangle f in segment s is beta_{s,f}, assigned for the pair as by ArapInterpolator
/// (assign_rotations() with the segment's turn).
/// - piecewise: segment s is ArapInterpolator of its pair at u = (t - T_s) / (T_{s+1} - T_s);
///   rotations() (relative to shape 0) are sum_{r<s} beta_{r,f} + u beta_{s,f}, continuous.
/// - smooth: the rest shape is shape 0. At keyframe j the map of triangle f from shape 0 is
///   polar-decomposed, A = R(phi) S_j; its angle theta_{j,f} = phi + 2 pi k with k making it
///   closest to theta_{j-1,f} + beta_{j-1,f} (unwrapped across segments, theta_0 = 0). A
///   KeyframeSpline (C1, periodic with loop) through the keyframes of theta, of the three entries
///   of log S_j (the matrix logarithm: a spline of S itself overshoots out of the positive
///   definite matrices) and of the anchor (the area-weighted centroid or the anchor vertex,
///   ArapOptions::anchor) gives A_f(t) = R(theta_f(t)) exp(L_f(t)); the frame is the eq. 4.10
///   solve of ArapFrameSolver on shape 0 with the untangling of ArapOptions, translated to the
///   anchor. rotations() are theta_f(t).
/// With K = 2 and no loop both modes are ArapInterpolator of the pair at t' = (t - T_0) /
/// (T_1 - T_0): the two-shape output, unchanged (its stretch is linear, not log-linear, in t).
/// `linear` method: each vertex on a spline (smooth) or on straight segments (piecewise).
class KeyframeInterpolator {
public:
  /// @throws InvalidInput for fewer than 2 shapes, times not in [0, 1], not strictly increasing
  ///   or of the wrong count, a turns count that differs from the segments', or what
  ///   ArapInterpolator throws for a pair (prefixed "shapes j and k: ").
  /// @throws SolverError if a factorisation fails.
  explicit KeyframeInterpolator(const KeyframeMesh& mesh, const KeyframeOptions& options = {});
  ~KeyframeInterpolator();
  KeyframeInterpolator(KeyframeInterpolator&&) noexcept;
  KeyframeInterpolator& operator=(KeyframeInterpolator&&) noexcept;

  /// #V by 2 vertex positions at t. @throws InvalidInput if t is not in [0, 1].
  Points2 evaluate(double t) const;
  /// #F per-triangle rotation angles at t, radians relative to shape 0 (zero for linear).
  Eigen::VectorXd rotations(double t) const;
  /// The keyframe times T_j (K, or K + 1 with loop).
  const std::vector<double>& times() const;
  /// The shape shown at keyframe j (j, or 0 for the loop's last).
  int keyframe_shape(int j) const;
  /// The rotation assignment of every segment.
  std::vector<RotationAssignment> rotation_assignments() const;

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace morphkit
