// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/interpolation/triangle_maps.h"

#include <algorithm>
#include <cmath>

#include "core/geometry/edge_matrix.h"
#include "core/geometry/pi.h"
#include "core/geometry/rotation_matrix.h"
#include "core/geometry/triangle_min_angle.h"

namespace morphkit {
namespace {

// Degrees as (radians * 180) / pi, the rounding the rotation assignment was tuned with.
double min_angle_deg(const Points2& V, int a, int b, int c) {
  return triangle_min_angle(V.row(a), V.row(b), V.row(c)) * 180.0 / kPi;
}

}  // namespace

TriangleMaps triangle_maps(const Points2& from, const Points2& to, const Triangles& F) {
  const int nf = static_cast<int>(F.rows());
  TriangleMaps out{Eigen::VectorXd(nf), std::vector<Eigen::Matrix2d>(nf), Eigen::VectorXd(nf)};
  for (int f = 0; f < nf; ++f) {
    const int a = F(f, 0), b = F(f, 1), c = F(f, 2);
    const Eigen::Matrix2d A = edge_matrix(to, a, b, c) * edge_matrix(from, a, b, c).inverse();
    // det A > 0 makes S = R^T A symmetric positive definite.
    out.angles[f] = std::atan2(A(1, 0) - A(0, 1), A(0, 0) + A(1, 1));
    Eigen::Matrix2d& S = out.stretches[f];
    S = rotation_matrix(out.angles[f]).transpose() * A;
    S(0, 1) = S(1, 0) = 0.5 * (S(0, 1) + S(1, 0));
    out.min_angles[f] = std::min(min_angle_deg(from, a, b, c), min_angle_deg(to, a, b, c));
  }
  return out;
}

}  // namespace morphkit
