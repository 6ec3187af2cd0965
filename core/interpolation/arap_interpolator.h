// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// As-rigid-as-possible interpolation of a compatible mesh pair (thesis 4.1.3, Alexa, Cohen-Or and
/// Levin 2000).
#include <Eigen/Core>
#include <memory>

#include "core/interpolation/arap_frame_solver.h"
#include "core/interpolation/rotation_assignment.h"
#include "core/triangulation/compatible_mesh.h"

namespace morphkit {

enum class InterpolationMethod {
  arap,    ///< rigid interpolation, thesis eq. 4.10
  linear,  ///< each vertex on a straight line: (1 - t) source + t target (baseline)
};

/// Options of ArapInterpolator and arap_interpolate(); defaults are the arap-interp defaults.
struct ArapOptions {
  InterpolationMethod method = InterpolationMethod::arap;
  RotationAssignmentOptions rotation;  ///< how the per-triangle angles beta are chosen
  /// Translation, which eq. 4.10 leaves free. -1 (default): the area-weighted centroid
  /// sum_i w_i v_i moves on a straight line, w_i = (sum of the source areas of the triangles at
  /// vertex i) / (3 * source area), the same weights at every t, so the frame is the energy
  /// minimiser translated. K >= 0: vertex K moves on a straight line from source to target.
  /// A mesh of several parts (connected components) has one translation per part: each part's
  /// centroid (weights normalised within the part) moves on a straight line, except that the
  /// part holding anchor K follows K.
  int anchor = -1;
  /// Untangling (not in the thesis): when the frame at t has folded triangles (det B_f <= 0),
  /// the weights in eq. 4.10 of the triangles squeezed below untangle_ratio of their prescribed
  /// area change (det B_f <= ratio * det A_f(t), the folded ones included) are multiplied by
  /// untangle_factor and the frame is solved again (a new factorisation), up to untangle_rounds
  /// times; the frame with the fewest folded triangles is kept. 0 rounds: plain eq. 4.10.
  /// Frames without folds cost one determinant per triangle extra.
  int untangle_rounds = 12;
  double untangle_factor = 8.0;
  double untangle_ratio = 0.1;
};

/// Factorises once, then evaluates any t in [0, 1]. Per triangle f the affine map A_f from the
/// source to the target triangle is split by polar decomposition, A_f = R(beta_f) S_f, and
/// A_f(t) = R(t beta_f) ((1 - t) I + t S_f); the vertices V(t) minimise
/// sum_f || B_f(t) - A_f(t) ||_F^2 (eq. 4.10, unweighted), where B_f(t) maps the source triangle
/// onto the triangle of V(t). The normal matrix (a #V by #V Laplacian without one fixed vertex per
/// part) is factorised by SimplicialLDLT; each evaluate() is one right-hand side and
/// back-substitution (plus the untangling rounds of ArapOptions when the frame folds). evaluate(0)
/// and evaluate(1) return the source and target verbatim.
class ArapInterpolator {
public:
  /// @param mesh  a compatible mesh, every triangle counter-clockwise with positive area in both.
  /// @throws InvalidInput for size mismatch, an index out of range, a triangle with non-positive
  ///   area in source or target, an anchor or start triangle out of range.
  /// @throws SolverError if the factorisation fails.
  explicit ArapInterpolator(const CompatibleMesh& mesh, const ArapOptions& options = {});
  ~ArapInterpolator();
  ArapInterpolator(ArapInterpolator&&) noexcept;
  ArapInterpolator& operator=(ArapInterpolator&&) noexcept;

  /// #V by 2 vertex positions at time t. @throws InvalidInput if t is not in [0, 1].
  Points2 evaluate(double t) const;
  /// Same, into `out` (resized), for repeated use without reallocating.
  void evaluate(double t, Points2& out) const;
  /// #F per-triangle rotation angles at time t: t * beta (radians; zero for linear).
  Eigen::VectorXd rotations(double t) const;
  /// The assigned angles beta and their statistics.
  const RotationAssignment& rotation_assignment() const;

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// The untangling fields of `options` for ArapFrameSolver.
UntangleOptions untangle_options(const ArapOptions& options);

/// One-off ArapInterpolator(mesh, options).evaluate(t).
Points2 arap_interpolate(const CompatibleMesh& mesh, double t, const ArapOptions& options = {});

}  // namespace morphkit
