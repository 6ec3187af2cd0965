// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/render/triangle_values.h"

#include <Eigen/Dense>
#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "core/errors.h"

using morphkit::ColorBy;
using morphkit::InvalidInput;
using morphkit::Points2;
using morphkit::triangle_values;
using morphkit::TriangleLayers;
using morphkit::Triangles;

namespace {

// Two triangles of the unit square.
struct Square {
  Points2 V = Points2(4, 2);
  Triangles F = Triangles(2, 3);
  Square() {
    V << 0, 0, 1, 0, 1, 1, 0, 1;
    F << 0, 1, 2, 0, 2, 3;
  }
};

// V mapped by x -> A x + t.
Points2 mapped(const Points2& V, const Eigen::Matrix2d& A, const Eigen::RowVector2d& t) {
  Points2 out = V;
  for (Eigen::Index i = 0; i < V.rows(); ++i)
    out.row(i) = (A * V.row(i).transpose()).transpose() + t;
  return out;
}

}  // namespace

TEST_CASE("triangle_values: distortion of known affine maps", "[render]") {
  const Square s;
  const Eigen::RowVector2d t(3, -4);
  Eigen::Matrix2d A = Eigen::Matrix2d::Identity();
  auto values = [&](const Points2& frame) {
    return triangle_values(ColorBy::distortion, s.V, frame, s.F, {}, {});
  };
  CHECK(values(s.V).isApproxToConstant(1.0, 1e-12));
  const double c = std::cos(0.7), sn = std::sin(0.7);
  A << 2.5 * c, -2.5 * sn, 2.5 * sn, 2.5 * c;  // a similarity: no distortion
  CHECK(values(mapped(s.V, A, t)).isApproxToConstant(1.0, 1e-12));
  A << 3, 0, 0, 1;  // stretched 3 times along x
  CHECK(values(mapped(s.V, A, t)).isApproxToConstant(3.0, 1e-12));
  A << 1, 2, 0, 1;  // a shear: sigma_1 / sigma_2 = (1 + sqrt 2)^2
  CHECK(values(mapped(s.V, A, t)).isApproxToConstant(std::pow(1 + std::sqrt(2.0), 2), 1e-12));
  A << -1, 0, 0, 1;  // mirrored: inverted triangles
  const Eigen::VectorXd mirrored = values(mapped(s.V, A, t));
  CHECK(std::isnan(mirrored[0]));
  CHECK(std::isnan(mirrored[1]));
  Points2 collapsed = s.V;
  collapsed.row(2) = collapsed.row(0);  // vertex 2 onto vertex 0: both triangles degenerate
  CHECK(std::isnan(values(collapsed)[0]));
  const Eigen::VectorXd from_degenerate =
      triangle_values(ColorBy::distortion, collapsed, s.V, s.F, {}, {});
  CHECK(std::isnan(from_degenerate[0]));
}

TEST_CASE("triangle_values: distortion is the ratio of the singular values of random maps",
          "[render]") {
  const Square s;
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> u(-3, 3);
  int checked = 0;
  for (int trial = 0; trial < 200; ++trial) {
    Eigen::Matrix2d A;
    A << u(rng), u(rng), u(rng), u(rng);
    if (!(A.determinant() > 0.1)) continue;
    const Eigen::JacobiSVD<Eigen::Matrix2d> svd(A);
    const double expected = svd.singularValues()[0] / svd.singularValues()[1];
    // The source: the square moved by a random similarity, which changes nothing.
    const double a = u(rng), k = std::exp(0.5 * u(rng));
    Eigen::Matrix2d R;
    R << k * std::cos(a), -k * std::sin(a), k * std::sin(a), k * std::cos(a);
    const Points2 source = mapped(s.V, R, {u(rng), u(rng)});
    const Points2 frame = mapped(source, A, {u(rng), u(rng)});
    const Eigen::VectorXd v = triangle_values(ColorBy::distortion, source, frame, s.F, {}, {});
    INFO("trial " << trial);
    CHECK(v[0] == Approx(expected).epsilon(1e-9));
    CHECK(v[1] == Approx(expected).epsilon(1e-9));
    CHECK(v[0] >= 1.0);
    ++checked;
  }
  CHECK(checked > 50);
}

TEST_CASE("triangle_values: rotation, depth and part are passed through", "[render]") {
  const Square s;
  Eigen::VectorXd rotations(2);
  rotations << 0.25, -1.5;
  CHECK(triangle_values(ColorBy::rotation, s.V, s.V, s.F, rotations, {}) == rotations);
  TriangleLayers layers;
  layers.depth.resize(2);
  layers.depth << 3, 1;
  layers.part.resize(2);
  layers.part << 1, 0;
  layers.part_names = {"torso", "arm"};
  CHECK(triangle_values(ColorBy::depth, s.V, s.V, s.F, {}, layers) == layers.depth);
  CHECK(triangle_values(ColorBy::part, s.V, s.V, s.F, {}, layers) == Eigen::Vector2d(1, 0));
}

TEST_CASE("triangle_values: absent or mis-sized values throw InvalidInput", "[render]") {
  const Square s;
  CHECK_THROWS_WITH(triangle_values(ColorBy::rotation, s.V, s.V, s.F, {}, {}),
                    Catch::Contains("no rotations"));
  CHECK_THROWS_AS(triangle_values(ColorBy::rotation, s.V, s.V, s.F, Eigen::VectorXd::Zero(3), {}),
                  InvalidInput);
  CHECK_THROWS_WITH(triangle_values(ColorBy::depth, s.V, s.V, s.F, {}, {}),
                    Catch::Contains("no per-triangle depth"));
  CHECK_THROWS_WITH(triangle_values(ColorBy::part, s.V, s.V, s.F, {}, {}),
                    Catch::Contains("no body parts"));
  TriangleLayers short_layers;
  short_layers.depth = Eigen::VectorXd::Zero(1);
  CHECK_THROWS_AS(triangle_values(ColorBy::depth, s.V, s.V, s.F, {}, short_layers), InvalidInput);
  CHECK_THROWS_AS(triangle_values(ColorBy::distortion, s.V, s.V.topRows(3), s.F, {}, {}),
                  InvalidInput);
  Triangles bad = s.F;
  bad(1, 2) = 4;
  CHECK_THROWS_AS(triangle_values(ColorBy::distortion, s.V, s.V, bad, {}, {}), InvalidInput);
}
