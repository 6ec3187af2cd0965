// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/geometry/degenerate_triangles.h"

#include <algorithm>
#include <string>

#include "core/errors.h"
#include "core/geometry/vec2.h"

namespace morphkit {

std::vector<int> degenerate_triangles(const Points2& V, const Triangles& F) {
  std::vector<int> out;
  if (F.rows() == 0 || V.rows() == 0) return out;
  const double diagonal = (V.colwise().maxCoeff() - V.colwise().minCoeff()).norm();
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    Vec2 p[3];
    for (int k = 0; k < 3; ++k) {
      const int i = F(f, k);
      if (i < 0 || i >= V.rows())
        throw InvalidInput("degenerate_triangles: index " + std::to_string(i) + " out of range");
      p[k] = V.row(i).transpose();
    }
    const double longest =
        std::max({(p[1] - p[0]).norm(), (p[2] - p[1]).norm(), (p[0] - p[2]).norm()});
    if (orient2(p[0], p[1], p[2]) <= kDegenerateHeight * longest * diagonal)
      out.push_back(static_cast<int>(f));
  }
  return out;
}

}  // namespace morphkit
