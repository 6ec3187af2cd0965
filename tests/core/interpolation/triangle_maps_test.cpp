// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/interpolation/triangle_maps.h"

#include <catch2/catch.hpp>

#include "core/geometry/edge_matrix.h"
#include "core/geometry/rotation_matrix.h"
#include "core/posture/random.h"

using Catch::Detail::Approx;
using namespace morphkit;

TEST_CASE("triangle_maps: R(angle) S reproduces each map, S symmetric positive definite",
          "[interpolation]") {
  Random r(5);
  Points2 from(3, 2), to(3, 2);
  from << 0, 0, 2, 0, 0.5, 1.5;
  Triangles F(1, 3);
  F << 0, 1, 2;
  for (int i = 0; i < 50; ++i) {
    const double angle = r.uniform(-3.1, 3.1);
    Eigen::Matrix2d S;
    const double off = r.uniform(-0.3, 0.3);
    S << r.uniform(0.5, 2.0), off, off, r.uniform(0.5, 2.0);
    const Eigen::Matrix2d A = rotation_matrix(angle) * S;
    for (int v = 0; v < 3; ++v) to.row(v) = (A * from.row(v).transpose()).transpose();
    to.rowwise() += Eigen::RowVector2d(r.uniform(-5, 5), r.uniform(-5, 5));
    const TriangleMaps m = triangle_maps(from, to, F);
    CHECK(m.angles[0] == Approx(angle).margin(1e-12));
    CHECK((m.stretches[0] - S).norm() < 1e-12);
    CHECK(m.stretches[0](0, 1) == m.stretches[0](1, 0));
    CHECK((rotation_matrix(m.angles[0]) * m.stretches[0] -
           edge_matrix(to, 0, 1, 2) * edge_matrix(from, 0, 1, 2).inverse())
              .norm() < 1e-12);
    CHECK(m.min_angles[0] > 0);
    CHECK(m.min_angles[0] < 60.0 + 1e-12);
  }
}
