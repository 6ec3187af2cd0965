// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Moving least squares deformation (Schaefer, McPhail and Warren 2006; thesis 4.1.2, eqs.
/// 4.4-4.9).
#include <Eigen/Core>
#include <cstddef>
#include <vector>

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

/// MLS with fixed control points p evaluated at fixed nodes v_k for any number of target sets
/// q: everything that depends only on p and v_k is computed once, so that f(v_k) for a new q
/// costs O(#P) multiply-adds per node, with no distance, power or division (the rigid variant
/// keeps one square root and one division to normalise its rotation).
///
/// What is precomputed per node v (Schaefer et al. 2006, thesis eqs. 4.5-4.9): the weights w_i
/// (eq. 4.7) with W = sum w_i, the centroid p* and x = v - p*, p^_i = p_i - p*, and the matrices
/// A_i, folded with the q* weights w_i / W into one coefficient per control. Because
/// sum_i w_i p^_i = 0, the terms in q* cancel (sum_i A_i q^_i = sum_i A_i q_i), so f is linear in q
/// except for the rigid normalisation. In complex numbers (z = x + iy):
///   - affine:     f = sum_i a_i q_i,  a_i = w_i / W + x^T (sum_j w_j p^_j p^_j^T)^-1 w_i p^_i
///                 (real a_i: eq. 4.6);
///   - similarity: f = sum_i c_i q_i,  c_i = w_i / W + x w_i conj(p^_i) / mu_s,
///                 mu_s = sum_j w_j |p^_j|^2 (complex c_i: eq. 4.8);
///   - rigid:      f = sum_i a_i q_i + |x| g / |g|,  g = sum_i b_i q_i,  a_i = w_i / W,
///                 b_i = x w_i conj(p^_i) / W (complex b_i: eq. 4.9; g = 0 gives f = q* + x).
/// A node on a control point p_i gets a_i = 1 (c_i = 1) and nothing else, so f(p_i) = q_i.
/// The result equals MlsWarp(p, q).map(v_k) up to rounding.
///
/// The coefficients take 1 (affine), 2 (similarity) or 3 (rigid) doubles per node and control;
/// when that exceeds `max_values` they are not stored but recomputed at every map_nodes call
/// (same numbers, the cost of MlsWarp::map). Thread safety: map_nodes is const and may run
/// concurrently.
class MlsPrecomputed {
public:
  /// @param p      #P by 2 fixed control points, validated as by MlsWarp.
  /// @param nodes  #N by 2 points where f is wanted.
  /// @param max_values  store the coefficients only if they take at most this many doubles
  ///   (0: never; default 2^23, 64 MiB).
  /// @throws InvalidInput as MlsWarp for p.
  MlsPrecomputed(Points2 p, Points2 nodes, MlsOptions options = {},
                 std::size_t max_values = std::size_t{1} << 23);

  /// f(v_k) for targets q (#P by 2) at every node: out gets 2 #N values, x and y interleaved.
  /// @throws InvalidInput if q has a different number of rows than p or a non-finite value.
  void map_nodes(const Points2& q, std::vector<double>& out) const;

  bool precomputed() const { return stored_; }
  Eigen::Index nodes() const { return nodes_.rows(); }
  const Points2& node_points() const { return nodes_; }

private:
  int per_control() const;
  // Coefficients of node v into coef (per_control() * #P) and extra (3: x, |x| for rigid).
  void coefficients(const Eigen::Vector2d& v, double* coef, double* extra) const;
  Eigen::Vector2d evaluate(const double* coef, const double* extra, const Points2& q) const;

  Points2 p_, nodes_;
  MlsOptions options_;
  bool stored_ = false;
  std::vector<double> coef_, extra_;
};

}  // namespace morphkit
