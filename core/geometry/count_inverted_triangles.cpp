// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/geometry/count_inverted_triangles.h"

#include "core/geometry/vec2.h"

namespace morphkit {

int count_inverted_triangles(const Points2& V, const Triangles& F) {
  int n = 0;
  for (Eigen::Index f = 0; f < F.rows(); ++f)
    n += !(orient2(V.row(F(f, 0)), V.row(F(f, 1)), V.row(F(f, 2))) > 0);
  return n;
}

}  // namespace morphkit
