// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/render/triangle_values.h"

#include <Eigen/Dense>
#include <cmath>
#include <limits>

#include "core/errors.h"

namespace morphkit {
namespace {

Eigen::Matrix2d edges(const Points2& V, const Triangles& F, Eigen::Index f) {
  Eigen::Matrix2d E;
  E.col(0) = (V.row(F(f, 1)) - V.row(F(f, 0))).transpose();
  E.col(1) = (V.row(F(f, 2)) - V.row(F(f, 0))).transpose();
  return E;
}

// sigma_1 / sigma_2 of a 2 by 2 matrix with positive determinant, from its Frobenius norm and
// determinant: sigma_1,2^2 = (n ± sqrt(n^2 - 4 d^2)) / 2.
double condition(const Eigen::Matrix2d& B) {
  const double d = B.determinant(), n = B.squaredNorm();
  if (!(d > 0)) return std::numeric_limits<double>::quiet_NaN();
  const double root = std::sqrt(std::max(0.0, n * n - 4 * d * d));
  return std::sqrt((n + root) / (n - root > 0 ? n - root : std::numeric_limits<double>::min()));
}

}  // namespace

Eigen::VectorXd triangle_values(ColorBy what, const Points2& source, const Points2& frame,
                                const Triangles& F, const Eigen::VectorXd& rotations,
                                const TriangleLayers& layers) {
  const Eigen::Index nf = F.rows();
  if (what == ColorBy::rotation) {
    if (rotations.size() != nf) {
      throw InvalidInput(rotations.size() == 0
                             ? "the frame has no rotations (made with --no-rotations or "
                               "--method linear?)"
                             : "rotations: wrong count");
    }
    return rotations;
  }
  if (what == ColorBy::depth) {
    if (layers.depth.size() != nf) {
      throw InvalidInput(layers.depth.size() == 0 ? "the morph has no per-triangle depth"
                                                  : "depth: wrong count");
    }
    return layers.depth;
  }
  if (what == ColorBy::part) {
    if (layers.part.size() != nf) {
      throw InvalidInput(layers.part.size() == 0
                             ? "the morph has no body parts (they come from pose-deform)"
                             : "parts: wrong count");
    }
    return layers.part.cast<double>();
  }
  if (source.rows() != frame.rows()) throw InvalidInput("frame and source sizes differ");
  Eigen::VectorXd values(nf);
  for (Eigen::Index f = 0; f < nf; ++f) {
    for (int k = 0; k < 3; ++k) {
      if (F(f, k) < 0 || F(f, k) >= source.rows()) throw InvalidInput("index out of range");
    }
    const Eigen::Matrix2d S = edges(source, F, f);
    if (S.determinant() == 0) {
      values[f] = std::numeric_limits<double>::quiet_NaN();
      continue;
    }
    values[f] = condition(edges(frame, F, f) * S.inverse());
  }
  return values;
}

}  // namespace morphkit
