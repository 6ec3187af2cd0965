// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/geometry/parts_problem.h"

#include <algorithm>

#include "core/geometry/polygon_with_holes_problem.h"

namespace morphkit {
namespace {

// A square strictly around loops A and B, for asking polygon_with_holes_problem() how the two
// loops lie as holes of it: crossing, touching, one inside the other, or apart.
Points2 box_around(const Points2& A, const Points2& B) {
  const Eigen::RowVector2d lo = A.colwise().minCoeff().cwiseMin(B.colwise().minCoeff());
  const Eigen::RowVector2d hi = A.colwise().maxCoeff().cwiseMax(B.colwise().maxCoeff());
  const double pad = 1.0 + (hi - lo).maxCoeff();
  Points2 box(4, 2);
  box << lo(0) - pad, lo(1) - pad, hi(0) + pad, lo(1) - pad, hi(0) + pad, hi(1) + pad, lo(0) - pad,
      hi(1) + pad;
  return box;
}

// Problem of loops A and B as two holes of a box, or nullopt when they lie apart.
std::optional<std::string> relation(const Points2& A, const Points2& B) {
  return polygon_with_holes_problem({box_around(A, B), {A, B}});
}

}  // namespace

std::optional<std::string> parts_problem(const std::vector<PolygonWithHoles>& parts) {
  if (parts.size() == 1) return polygon_with_holes_problem(parts[0]);
  for (std::size_t k = 0; k < parts.size(); ++k) {
    if (auto problem = polygon_with_holes_problem(parts[k])) {
      return "part " + std::to_string(k) + ": " + *problem;
    }
  }
  for (std::size_t j = 0; j < parts.size(); ++j) {
    for (std::size_t k = j + 1; k < parts.size(); ++k) {
      const std::string name = "parts " + std::to_string(j) + " and " + std::to_string(k);
      const auto r = relation(parts[j].outer, parts[k].outer);
      if (!r) continue;
      // "holes 0 and 1 cross at ..." / "... touch at ...", or "hole a is inside hole b".
      const std::size_t at = r->find(" cross at ") != std::string::npos ? r->find(" cross at ")
                                                                        : r->find(" touch at ");
      if (at != std::string::npos) return name + r->substr(at);
      const bool k_in_j = r->find("hole 1 is inside hole 0") != std::string::npos;
      const PolygonWithHoles& outside = k_in_j ? parts[j] : parts[k];
      const PolygonWithHoles& inside = k_in_j ? parts[k] : parts[j];
      const bool in_a_hole =
          std::any_of(outside.holes.begin(), outside.holes.end(), [&](const Points2& h) {
            return !polygon_with_holes_problem({h, {inside.outer}});
          });
      if (!in_a_hole) {
        return "part " + std::to_string(k_in_j ? k : j) + " overlaps part " +
               std::to_string(k_in_j ? j : k);
      }
    }
  }
  return std::nullopt;
}

}  // namespace morphkit
