// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Moving least squares deformation (Schaefer, McPhail and Warren 2006; thesis 4.1.2, eqs.
/// 4.4-4.9).
#include <Eigen/Core>

#include "core/geometry/polygon.h"

namespace morphkit {

enum class MlsVariant { affine, similarity, rigid };

struct MlsOptions {
  MlsVariant variant = MlsVariant::rigid;  ///< Default rigid.
  double alpha = 1.0;  ///< > 0: weights w_i = 1 / |p_i - v|^(2 alpha) (eq. 4.7). Default 1.
};

/// f(v) = l_v(v), where l_v is the affine map, similarity or rigid motion that best takes the
/// control points p_i to q_i in the weighted least-squares sense of eq. 4.5 with the weights of
/// v (eq. 4.7). Interpolates: f(p_i) = q_i exactly. When q is one affine map (affine variant),
/// similarity (similarity) or rigid motion (rigid) of p, f is exactly that map. The rigid
/// variant keeps |f(v) - q*| = |v - p*| (eq. 4.9); the similarity variant scales it.
/// For backward mapping give p in the output frame and q in the image sampled.
class MlsWarp {
public:
  /// @param p, q  #P by 2 control points (pixels), row i of p moves to row i of q.
  /// @throws InvalidInput for different counts, fewer than 3 points (affine; not all on one
  ///   line either) or 2 points (similarity, rigid), coinciding points of p, non-finite values
  ///   or alpha <= 0.
  MlsWarp(Points2 p, Points2 q, MlsOptions options = {});

  /// f(v) evaluated exactly (no grid).
  Eigen::Vector2d map(const Eigen::Vector2d& v) const;

private:
  Points2 p_, q_;
  MlsOptions options_;
};

}  // namespace morphkit
