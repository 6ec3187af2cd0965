// SPDX-License-Identifier: GPL-3.0-or-later
// ArapInterpolator on meshes with holes (issue 22): the rotation walk and the translation anchor
// on a multiply-connected mesh, and every frame's loops still a valid polygon with holes.
#include <catch2/catch.hpp>
#include <cmath>
#include <utility>
#include <vector>

#include "core/geometry/polygon_with_holes_problem.h"
#include "core/interpolation/arap_interpolator.h"
#include "core/interpolation/frame_quality.h"
#include "core/triangulation/compatible_triangulation_with_holes.h"
#include "core/triangulation/holes_helpers.h"

namespace {

constexpr double kPi = 3.14159265358979323846;

using morphkit::ArapInterpolator;
using morphkit::ArapOptions;
using morphkit::CompatibleMesh;
using morphkit::Points2;
using morphkit::PolygonWithHoles;

Points2 turned(const Points2& P, double degrees, double dx, double dy) {
  const double c = std::cos(degrees * kPi / 180), s = std::sin(degrees * kPi / 180);
  Points2 Q(P.rows(), 2);
  for (Eigen::Index i = 0; i < P.rows(); ++i) {
    Q(i, 0) = c * P(i, 0) - s * P(i, 1) + dx;
    Q(i, 1) = s * P(i, 0) + c * P(i, 1) + dy;
  }
  return Q;
}

PolygonWithHoles turned(const PolygonWithHoles& S, double degrees) {
  PolygonWithHoles T{turned(S.outer, degrees, 3.0, -2.0), {}};
  for (const Points2& h : S.holes) T.holes.push_back(turned(h, degrees, 3.0, -2.0));
  return T;
}

// The loops of a frame (rows of V along mesh.boundary and mesh.holes) as a polygon with holes.
PolygonWithHoles frame_loops(const CompatibleMesh& mesh, const Points2& V) {
  const auto loop = [&](const std::vector<int>& l) {
    Points2 P(static_cast<Eigen::Index>(l.size()), 2);
    for (std::size_t i = 0; i < l.size(); ++i) P.row(static_cast<Eigen::Index>(i)) = V.row(l[i]);
    return P;
  };
  PolygonWithHoles S{loop(mesh.boundary), {}};
  for (const auto& h : mesh.holes) S.holes.push_back(loop(h));
  return S;
}

}  // namespace

TEST_CASE("ArapInterpolator: a shape with 2 holes turned by 120 and 200 degrees stays rigid") {
  for (std::uint64_t seed : {3u, 11u}) {
    const PolygonWithHoles P = morphkit::test::random_shape_with_holes(seed, 10, {5, 6});
    for (double degrees : {120.0, 200.0}) {
      const CompatibleMesh mesh =
          morphkit::compatible_triangulation_with_holes(P, turned(P, degrees));
      REQUIRE(mesh.holes.size() == 2);
      ArapOptions o;
      o.rotation.turn_deg = degrees;
      const ArapInterpolator arap(mesh, o);
      for (int i = 0; i <= 10; ++i) {
        const double t = i / 10.0;
        const Points2 V = arap.evaluate(t);
        const auto q = morphkit::frame_quality(mesh.source, V, mesh.triangles);
        INFO("seed " << seed << ", " << degrees << " degrees, t = " << t);
        CHECK(q.inverted == 0);
        CHECK(std::abs(q.min_singular - 1) < 1e-6);
        CHECK(std::abs(q.max_singular - 1) < 1e-6);
        CHECK_FALSE(morphkit::polygon_with_holes_problem(frame_loops(mesh, V)));
      }
    }
  }
}

TEST_CASE("ArapInterpolator: a frame to a ring keeps its hole, also with a hole vertex as anchor") {
  const PolygonWithHoles frame{morphkit::test::square_loop(0, 0, 10, 10),
                               {morphkit::test::square_loop(3, 3, 7, 7, true)}};
  PolygonWithHoles ring;
  for (const auto& [r, cw] : {std::pair{6.0, false}, std::pair{2.0, true}}) {
    Points2 L(4, 2);
    for (int k = 0; k < 4; ++k) {
      L(k, 0) = 5 + r * std::cos(kPi / 4 + k * kPi / 2);
      L(k, 1) = 5 + r * std::sin(kPi / 4 + k * kPi / 2);
    }
    if (cw) L = L.colwise().reverse().eval();
    (cw ? ring.holes.emplace_back() : ring.outer) = L;
  }
  const CompatibleMesh mesh = morphkit::compatible_triangulation_with_holes(frame, ring);
  const int anchor = mesh.holes[0][0];
  for (int a : {-1, anchor}) {
    ArapOptions o;
    o.anchor = a;
    const ArapInterpolator arap(mesh, o);
    CHECK(arap.evaluate(0.0) == mesh.source);
    CHECK(arap.evaluate(1.0) == mesh.target);
    for (int i = 1; i < 10; ++i) {
      const double t = i / 10.0;
      const Points2 V = arap.evaluate(t);
      INFO("anchor " << a << ", t = " << t);
      CHECK(morphkit::frame_quality(mesh.source, V, mesh.triangles).inverted == 0);
      CHECK_FALSE(morphkit::polygon_with_holes_problem(frame_loops(mesh, V)));
      if (a >= 0) {  // the anchor moves on a straight line
        const Eigen::RowVector2d want = (1 - t) * mesh.source.row(a) + t * mesh.target.row(a);
        CHECK((V.row(a) - want).norm() < 1e-9);
      }
    }
  }
}
