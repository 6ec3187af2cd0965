// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/geometry/mean_edge_length.h"

#include "core/errors.h"

namespace morphkit {

double mean_edge_length(const Points2& V, const Triangles& F) {
  if (F.rows() == 0) throw InvalidInput("mean_edge_length: no triangles");
  if (F.minCoeff() < 0 || F.maxCoeff() >= V.rows()) {
    throw InvalidInput("mean_edge_length: triangle vertex index out of range");
  }
  double edge_sum = 0;
  for (Eigen::Index f = 0; f < F.rows(); ++f)
    for (int k = 0; k < 3; ++k) edge_sum += (V.row(F(f, k)) - V.row(F(f, (k + 1) % 3))).norm();
  return edge_sum / (3.0 * static_cast<double>(F.rows()));
}

}  // namespace morphkit
