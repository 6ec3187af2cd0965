// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/interpolation/arap_frame_solver.h"

#include <catch2/catch.hpp>

#include "core/geometry/edge_matrix.h"
#include "core/interpolation/interpolation_cases.h"

using namespace morphkit;

TEST_CASE("ArapFrameSolver: the target's own maps give the target back, any fixed vertex",
          "[interpolation]") {
  const auto [P, Q] = test::bent_bar(8, 120);
  const CompatibleMesh mesh = test::triangulated(P, Q);
  const Triangles& F = mesh.triangles;
  std::vector<Eigen::Matrix2d> maps(F.rows());
  Eigen::VectorXd dets(F.rows());
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    const int a = F(f, 0), b = F(f, 1), c = F(f, 2);
    maps[f] = edge_matrix(mesh.target, a, b, c) * edge_matrix(mesh.source, a, b, c).inverse();
    dets[f] = maps[f].determinant();
  }
  for (int fixed : {0, 5, static_cast<int>(mesh.source.rows()) - 1}) {
    const ArapFrameSolver solver(mesh.source, F, fixed, {});
    Points2 out;
    solver.solve(maps, dets, mesh.target.row(fixed), out);
    CHECK((out - mesh.target).cwiseAbs().maxCoeff() < 1e-9);
    CHECK(solver.centroid_weights().sum() == Catch::Detail::Approx(1.0));
    CHECK(solver.centroid_weights().minCoeff() > 0);
  }
}
