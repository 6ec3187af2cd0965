// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/geometry/triangle_grid.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "core/errors.h"
#include "core/geometry/point_triangle_distance.h"

namespace morphkit {

TriangleGrid::TriangleGrid(Points2 V, Triangles F, double cell)
    : V_(std::move(V)), F_(std::move(F)) {
  if (V_.rows() == 0 || !V_.allFinite())
    throw InvalidInput("TriangleGrid: no or non-finite vertices");
  if (F_.rows() > 0 && (F_.minCoeff() < 0 || F_.maxCoeff() >= V_.rows())) {
    throw InvalidInput("TriangleGrid: triangle vertex index out of range");
  }
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const Eigen::RowVector2d lo = V_.colwise().minCoeff(), hi = V_.colwise().maxCoeff();
  origin_ = lo.transpose();
  const double extent = std::max(hi.x() - lo.x(), hi.y() - lo.y());
  cell_ = std::max({cell, extent / 512.0, 1e-9});
  nx_ = static_cast<int>((hi.x() - lo.x()) / cell_) + 1;
  ny_ = static_cast<int>((hi.y() - lo.y()) / cell_) + 1;
  cells_.assign(static_cast<std::size_t>(nx_) * ny_, {});
  for (Eigen::Index f = 0; f < F_.rows(); ++f) {
    double x0 = kInf, y0 = kInf, x1 = -kInf, y1 = -kInf;
    for (int k = 0; k < 3; ++k) {
      x0 = std::min(x0, V_(F_(f, k), 0)), x1 = std::max(x1, V_(F_(f, k), 0));
      y0 = std::min(y0, V_(F_(f, k), 1)), y1 = std::max(y1, V_(F_(f, k), 1));
    }
    for (int r = row(y0); r <= row(y1); ++r)
      for (int c = col(x0); c <= col(x1); ++c) cells_[index(c, r)].push_back(static_cast<int>(f));
  }
}

int TriangleGrid::col(double x) const {
  return std::clamp(static_cast<int>(std::floor((x - origin_.x()) / cell_)), 0, nx_ - 1);
}

int TriangleGrid::row(double y) const {
  return std::clamp(static_cast<int>(std::floor((y - origin_.y()) / cell_)), 0, ny_ - 1);
}

bool TriangleGrid::near_mesh(const Vec2& p, double tol) const {
  const double fx = (p.x() - origin_.x()) / cell_, fy = (p.y() - origin_.y()) / cell_;
  if (fx < -1 || fy < -1 || fx > nx_ + 1 || fy > ny_ + 1) return false;
  const int c = col(p.x()), r = row(p.y());
  for (int rr = std::max(0, r - 1); rr <= std::min(ny_ - 1, r + 1); ++rr) {
    for (int cc = std::max(0, c - 1); cc <= std::min(nx_ - 1, c + 1); ++cc) {
      for (int f : cells_[index(cc, rr)]) {
        if (point_triangle_distance(p, V_.row(F_(f, 0)), V_.row(F_(f, 1)), V_.row(F_(f, 2))) <=
            tol) {
          return true;
        }
      }
    }
  }
  return false;
}

}  // namespace morphkit
