// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/warp/mls_warp.h"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <random>
#include <vector>

#include "core/errors.h"

using namespace morphkit;

namespace {

const MlsVariant kVariants[] = {MlsVariant::affine, MlsVariant::similarity, MlsVariant::rigid};

Points2 random_points(std::mt19937& rng, int count, double lo = 0, double hi = 128) {
  std::uniform_real_distribution<double> u(lo, hi);
  Points2 P(count, 2);
  for (int i = 0; i < count; ++i) P.row(i) << u(rng), u(rng);
  return P;
}

Points2 moved(const Points2& P, double angle, double scale, double tx, double ty) {
  Points2 M = P;
  const double c = scale * std::cos(angle), s = scale * std::sin(angle);
  for (Eigen::Index i = 0; i < P.rows(); ++i) {
    M.row(i) << c * P(i, 0) - s * P(i, 1) + tx, s * P(i, 0) + c * P(i, 1) + ty;
  }
  return M;
}

}  // namespace

TEST_CASE("mls warp: unmoved controls give the identity, for every variant", "[warp]") {
  std::mt19937 rng(21);
  for (MlsVariant variant : kVariants) {
    const Points2 P = random_points(rng, 20);
    const MlsWarp warp(P, P, {variant, 1.0});
    const Points2 X = random_points(rng, 200, -30, 160);
    for (Eigen::Index i = 0; i < X.rows(); ++i) {
      CHECK((warp.map(X.row(i).transpose()) - X.row(i).transpose()).norm() < 1e-9);
    }
  }
}

TEST_CASE("mls warp: every control point lands exactly on its target", "[warp]") {
  std::mt19937 rng(22);
  for (MlsVariant variant : kVariants) {
    for (int trial = 0; trial < 10; ++trial) {
      const Points2 P = random_points(rng, 3 + trial * 2), Q = random_points(rng, 3 + trial * 2);
      const MlsWarp warp(P, Q, {variant, trial % 2 ? 1.0 : 1.5});
      for (Eigen::Index i = 0; i < P.rows(); ++i) {
        CHECK((warp.map(P.row(i).transpose()) - Q.row(i).transpose()).norm() == 0);
        // Close to a control the map is continuous: no jump onto q_i only at p_i itself.
        const Eigen::Vector2d near = P.row(i).transpose() + Eigen::Vector2d(1e-4, -1e-4);
        CHECK((warp.map(near) - Q.row(i).transpose()).norm() < 1e-2);
      }
    }
  }
}

TEST_CASE("mls warp: a translation or rotation of all controls moves every point by it", "[warp]") {
  std::mt19937 rng(23);
  const double motions[][3] = {{0, 12.5, -7}, {0.6, 0, 0}, {-2.5, 30, 4}, {3.1, -64, 64}};
  for (MlsVariant variant : kVariants) {
    for (const auto& m : motions) {
      const Points2 P = random_points(rng, 20);
      const MlsWarp warp(P, moved(P, m[0], 1, m[1], m[2]), {variant, 1.0});
      const Points2 X = random_points(rng, 200, -30, 160);
      const Points2 expected = moved(X, m[0], 1, m[1], m[2]);
      for (Eigen::Index i = 0; i < X.rows(); ++i) {
        CHECK((warp.map(X.row(i).transpose()) - expected.row(i).transpose()).norm() < 1e-8);
      }
    }
  }
}

TEST_CASE("mls warp: rigid keeps lengths about the centroid where similarity scales them",
          "[warp]") {
  std::mt19937 rng(24);
  const Points2 P = random_points(rng, 12);
  const Points2 Q = moved(P, 0.3, 2.0, 5, 5);  // turned and scaled twice
  const MlsWarp rigid(P, Q, {MlsVariant::rigid, 1.0});
  const MlsWarp similar(P, Q, {MlsVariant::similarity, 1.0});
  const Points2 X = random_points(rng, 300, -30, 160);
  std::vector<double> rigid_stretch;
  for (Eigen::Index i = 0; i < X.rows(); ++i) {
    const Eigen::Vector2d x = X.row(i).transpose();
    // The weighted centroids p*, q* of eq. 4.7 at x.
    Eigen::Vector2d ps = Eigen::Vector2d::Zero(), qs = Eigen::Vector2d::Zero();
    double ws = 0;
    for (Eigen::Index k = 0; k < P.rows(); ++k) {
      const double w = 1 / (P.row(k).transpose() - x).squaredNorm();
      ps += w * P.row(k).transpose(), qs += w * Q.row(k).transpose(), ws += w;
    }
    ps /= ws, qs /= ws;
    // Similarity: reproduces the scaling exactly, lengths about the centroid double.
    const Eigen::Vector2d y = moved(X.row(i), 0.3, 2.0, 5, 5).row(0).transpose();
    CHECK((similar.map(x) - y).norm() < 1e-8);
    CHECK((similar.map(x) - qs).norm() == Approx(2 * (x - ps).norm()).epsilon(1e-9));
    // Rigid (eq. 4.9): the length about the centroid is kept.
    CHECK((rigid.map(x) - qs).norm() == Approx((x - ps).norm()).epsilon(1e-9));
    const Eigen::Vector2d d(1e-3, 0.0);
    rigid_stretch.push_back((rigid.map(x + d) - rigid.map(x)).norm() / d.norm());
  }
  // Locally, rigid stretches the typical point much less than the controls' factor of 2.
  std::nth_element(rigid_stretch.begin(), rigid_stretch.begin() + 150, rigid_stretch.end());
  CHECK(rigid_stretch[150] < 1.5);
}

TEST_CASE("mls warp: too few points, collinear affine, mismatched counts are rejected", "[warp]") {
  Points2 two(2, 2), three(3, 2), line(4, 2), dup(3, 2);
  two << 0, 0, 10, 0;
  three << 0, 0, 10, 0, 0, 10;
  line << 0, 0, 1, 1, 2, 2, 3, 3;
  dup << 0, 0, 0, 0, 5, 5;
  CHECK_THROWS_WITH(MlsWarp(two, two, {MlsVariant::affine, 1}), Catch::Contains("at least 3"));
  CHECK_NOTHROW(MlsWarp(two, two, {MlsVariant::rigid, 1}));
  CHECK_THROWS_WITH(MlsWarp(three, two, {MlsVariant::rigid, 1}),
                    Catch::Contains("counts must match"));
  CHECK_THROWS_WITH(MlsWarp(line, line, {MlsVariant::affine, 1}), Catch::Contains("one line"));
  CHECK_THROWS_WITH(MlsWarp(dup, dup, {MlsVariant::similarity, 1}), Catch::Contains("coincide"));
  CHECK_THROWS_AS(MlsWarp(three, three, {MlsVariant::rigid, 0}), InvalidInput);
}

TEST_CASE("mls precomputed: node coefficients reproduce the exact warp for any targets", "[warp]") {
  std::mt19937 rng(21);
  const Points2 p = random_points(rng, 20);
  Points2 nodes(60, 2);
  nodes.topRows(40) = random_points(rng, 40, -20, 150);
  nodes.bottomRows(20) = p;  // nodes on the control points themselves
  for (MlsVariant variant : kVariants) {
    for (double alpha : {1.0, 1.7}) {
      const MlsOptions o{variant, alpha};
      const MlsPrecomputed stored(p, nodes, o), recomputed(p, nodes, o, 0);
      CHECK(stored.precomputed());
      CHECK_FALSE(recomputed.precomputed());
      for (int trial = 0; trial < 3; ++trial) {
        Points2 q = p + random_points(rng, 20, -15, 15);
        if (trial == 2) q = moved(p, 0.4, 1.0, 5, -3);
        std::vector<double> a, b;
        stored.map_nodes(q, a);
        recomputed.map_nodes(q, b);
        const MlsWarp exact(p, q, o);
        for (Eigen::Index k = 0; k < nodes.rows(); ++k) {
          const Eigen::Vector2d e = exact.map(nodes.row(k).transpose());
          CHECK(std::abs(a[2 * k] - e.x()) < 1e-7);
          CHECK(std::abs(a[2 * k + 1] - e.y()) < 1e-7);
          CHECK(a[2 * k] == b[2 * k]);
          CHECK(a[2 * k + 1] == b[2 * k + 1]);
        }
        for (Eigen::Index i = 0; i < 20; ++i) {  // exact on the controls
          CHECK(a[2 * (40 + i)] == q(i, 0));
          CHECK(a[2 * (40 + i) + 1] == q(i, 1));
        }
      }
    }
  }
}

TEST_CASE("mls precomputed: unmoved controls map every node onto itself", "[warp]") {
  std::mt19937 rng(22);
  const Points2 p = random_points(rng, 12), nodes = random_points(rng, 50, -30, 160);
  for (MlsVariant variant : kVariants) {
    std::vector<double> f;
    MlsPrecomputed(p, nodes, {variant, 1.0}).map_nodes(p, f);
    for (Eigen::Index k = 0; k < nodes.rows(); ++k) {
      CHECK(std::abs(f[2 * k] - nodes(k, 0)) < 1e-9);
      CHECK(std::abs(f[2 * k + 1] - nodes(k, 1)) < 1e-9);
    }
  }
}

TEST_CASE("mls precomputed: bad controls and targets are rejected", "[warp]") {
  Points2 two(2, 2), three(3, 2), nodes(1, 2);
  two << 1, 1, 5, 5;
  three << 1, 1, 5, 5, 9, 2;
  nodes << 3, 3;
  CHECK_THROWS_WITH(MlsPrecomputed(two, nodes, {MlsVariant::affine, 1.0}),
                    Catch::Contains("at least 3"));
  std::vector<double> out;
  CHECK_THROWS_WITH(MlsPrecomputed(two, nodes).map_nodes(three, out),
                    Catch::Contains("counts must match"));
}
