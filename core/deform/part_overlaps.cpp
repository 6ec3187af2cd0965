// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/deform/part_overlaps.h"

#include <algorithm>
#include <array>
#include <limits>

#include "core/errors.h"
#include "core/geometry/triangle_grid.h"
#include "core/geometry/triangle_intersection_area.h"
#include "core/geometry/vec2.h"

namespace morphkit {

std::vector<std::pair<int, int>> part_overlaps(const Points2& V, const Triangles& F,
                                               const Eigen::VectorXi& part, double cell,
                                               double min_area) {
  if (part.size() != F.rows()) throw InvalidInput("part_overlaps: one part per triangle needed");
  if (F.rows() == 0) return {};
  if (part.minCoeff() < 0) throw InvalidInput("part_overlaps: a negative part index");
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const TriangleGrid grid(V, F, cell);
  const int parts = part.maxCoeff() + 1;
  std::vector<double> area(static_cast<std::size_t>(parts) * parts, 0.0);  // [a * parts + b]
  auto triangle = [&](Eigen::Index f) {
    std::array<Vec2, 3> t = {V.row(F(f, 0)).transpose(), V.row(F(f, 1)).transpose(),
                             V.row(F(f, 2)).transpose()};
    if (orient2(t[0], t[1], t[2]) < 0) std::swap(t[1], t[2]);
    return t;
  };
  auto box = [&](Eigen::Index f) {
    Eigen::Vector4d b(kInf, kInf, -kInf, -kInf);
    for (int k = 0; k < 3; ++k) {
      b[0] = std::min(b[0], V(F(f, k), 0)), b[1] = std::min(b[1], V(F(f, k), 1));
      b[2] = std::max(b[2], V(F(f, k), 0)), b[3] = std::max(b[3], V(F(f, k), 1));
    }
    return b;
  };
  std::vector<Eigen::Vector4d> boxes(F.rows());
  for (Eigen::Index f = 0; f < F.rows(); ++f) boxes[f] = box(f);
  for (int r = 0; r < grid.ny(); ++r) {
    for (int c = 0; c < grid.nx(); ++c) {
      const std::vector<int>& in = grid.cell(c, r);
      for (std::size_t i = 0; i < in.size(); ++i) {
        for (std::size_t k = i + 1; k < in.size(); ++k) {
          const int f = in[i], g = in[k];
          int a = part[f], b = part[g];
          if (a == b) continue;
          if (a > b) std::swap(a, b);
          double& sum = area[static_cast<std::size_t>(a) * parts + b];
          if (sum > min_area) continue;
          const Eigen::Vector4d &bf = boxes[f], &bg = boxes[g];
          const double x0 = std::max(bf[0], bg[0]), y0 = std::max(bf[1], bg[1]);
          if (x0 >= std::min(bf[2], bg[2]) || y0 >= std::min(bf[3], bg[3])) continue;
          // Each pair is examined only in the cell holding the corner of its box overlap.
          if (grid.col(x0) != c || grid.row(y0) != r) continue;
          sum += triangle_intersection_area(triangle(f), triangle(g));
        }
      }
    }
  }
  std::vector<std::pair<int, int>> out;
  for (int a = 0; a < parts; ++a)
    for (int b = a + 1; b < parts; ++b)
      if (area[static_cast<std::size_t>(a) * parts + b] > min_area) out.emplace_back(a, b);
  return out;
}

}  // namespace morphkit
