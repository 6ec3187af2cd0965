// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/triangulation/mean_value_mapping.h"

#include <Eigen/SparseLU>
#include <map>

#include "core/errors.h"

namespace morphkit {

void map_interior_vertices(const std::vector<std::array<int, 3>>& tris,
                           const std::vector<Vec2>& from, const std::vector<bool>& is_interior,
                           std::vector<Vec2>& to) {
  const int n = static_cast<int>(from.size());
  std::vector<int> unknown(n, -1);
  int count = 0;
  for (int i = 0; i < n; ++i)
    if (is_interior[i]) unknown[i] = count++;
  if (count == 0) return;

  // Mean value weights: each triangle (j, a, b) with angle theta at j adds tan(theta/2)/|a - j| to
  // w_ja and tan(theta/2)/|b - j| to w_jb (Floater 2003), summed over the triangles around j.
  std::vector<std::map<int, double>> weights(count);
  for (const auto& t : tris) {
    for (int k = 0; k < 3; ++k) {
      const int j = t[k];
      if (unknown[j] < 0) continue;
      const int a = t[(k + 1) % 3], b = t[(k + 2) % 3];
      const Vec2 da = from[a] - from[j], db = from[b] - from[j];
      const double half_tan = std::tan(0.5 * angle_between(da, db));
      weights[unknown[j]][a] += half_tan / da.norm();
      weights[unknown[j]][b] += half_tan / db.norm();
    }
  }

  std::vector<Eigen::Triplet<double>> entries;
  Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(count, 2);
  for (int r = 0; r < count; ++r) {
    double total = 0.0;
    for (const auto& [k, w] : weights[r]) total += w;
    if (!(total > 0.0)) throw SolverError("mean value mapping: interior vertex without neighbours");
    entries.emplace_back(r, r, 1.0);
    for (const auto& [k, w] : weights[r]) {
      const double lambda = w / total;
      if (unknown[k] >= 0)
        entries.emplace_back(r, unknown[k], -lambda);
      else
        rhs.row(r) += lambda * to[k].transpose();
    }
  }
  Eigen::SparseMatrix<double> A(count, count);
  A.setFromTriplets(entries.begin(), entries.end());
  Eigen::SparseLU<Eigen::SparseMatrix<double>> lu;
  lu.compute(A);
  if (lu.info() != Eigen::Success) throw SolverError("mean value mapping: singular system");
  const Eigen::MatrixXd x = lu.solve(rhs);
  if (lu.info() != Eigen::Success) throw SolverError("mean value mapping: solve failed");
  for (int i = 0; i < n; ++i)
    if (unknown[i] >= 0) to[i] = x.row(unknown[i]).transpose();
}

}  // namespace morphkit
