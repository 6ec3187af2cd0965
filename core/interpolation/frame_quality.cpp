// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/interpolation/frame_quality.h"

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "core/errors.h"
#include "core/geometry/pi.h"
#include "core/geometry/triangle_angles.h"

namespace morphkit {
namespace {

Eigen::Matrix2d edges(const Points2& V, int a, int b, int c) {
  Eigen::Matrix2d E;
  E.col(0) = (V.row(b) - V.row(a)).transpose();
  E.col(1) = (V.row(c) - V.row(a)).transpose();
  return E;
}

}  // namespace

FrameQuality frame_quality(const Points2& source, const Points2& frame, const Triangles& F) {
  if (source.rows() != frame.rows()) throw InvalidInput("frame_quality: vertex counts differ");
  if (F.rows() == 0) throw InvalidInput("frame_quality: no triangles");
  if (F.minCoeff() < 0 || F.maxCoeff() >= source.rows()) {
    throw InvalidInput("frame_quality: triangle vertex index out of range");
  }
  FrameQuality q;
  q.min_angle = 180.0;
  q.min_singular = std::numeric_limits<double>::infinity();
  q.max_singular = 0;
  q.max_distortion = 1;
  double distortion_sum = 0, source_area = 0, frame_area = 0;
  int counted = 0;
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    const int a = F(f, 0), b = F(f, 1), c = F(f, 2);
    const Eigen::Matrix2d P = edges(source, a, b, c), Q = edges(frame, a, b, c);
    source_area += 0.5 * P.determinant();
    frame_area += 0.5 * Q.determinant();
    const std::array<double, 3> angles = triangle_angles(frame.row(a), frame.row(b), frame.row(c));
    q.min_angle = std::min({q.min_angle, angles[0], angles[1], angles[2]});
    const Eigen::Matrix2d B = Q * P.inverse();
    // Closed-form singular values of a 2x2 matrix, accurate enough for metrics.
    const double e = 0.5 * (B(0, 0) + B(1, 1)), g = 0.5 * (B(1, 0) - B(0, 1));
    const double h = 0.5 * (B(0, 0) - B(1, 1)), k = 0.5 * (B(1, 0) + B(0, 1));
    const double u = std::hypot(e, g), v = std::hypot(h, k);
    const double s1 = u + v, s2 = std::abs(u - v);
    q.max_singular = std::max(q.max_singular, s1);
    q.min_singular = std::min(q.min_singular, s2);
    if (Q.determinant() <= 0) {
      ++q.inverted;
      q.max_distortion = std::numeric_limits<double>::infinity();
      continue;
    }
    const double d = s1 / s2;
    q.max_distortion = std::max(q.max_distortion, d);
    distortion_sum += d;
    ++counted;
  }
  q.min_angle *= 180.0 / kPi;
  q.mean_distortion = counted ? distortion_sum / counted : std::numeric_limits<double>::infinity();
  q.area_ratio = frame_area / source_area;
  return q;
}

}  // namespace morphkit
