// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/geometry/triangle_intersection_area.h"

#include <catch2/catch.hpp>
#include <cmath>

#include "core/posture/random.h"

using Catch::Detail::Approx;
using namespace morphkit;

namespace {

using Tri = std::array<Vec2, 3>;

double area(const Tri& t) { return 0.5 * orient2(t[0], t[1], t[2]); }

// Fraction of a fine sample grid over the bounding square inside both triangles, times its area.
double sampled_overlap(const Tri& a, const Tri& b) {
  auto inside = [](const Tri& t, const Vec2& p) {
    return orient2(t[0], t[1], p) >= 0 && orient2(t[1], t[2], p) >= 0 &&
           orient2(t[2], t[0], p) >= 0;
  };
  const int n = 400;
  int hits = 0;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const Vec2 p(-2 + 4 * (i + 0.5) / n, -2 + 4 * (j + 0.5) / n);
      hits += inside(a, p) && inside(b, p);
    }
  return 16.0 * hits / (n * n);
}

}  // namespace

TEST_CASE("triangle intersection area: known overlaps", "[geometry]") {
  const Tri unit = {Vec2(0, 0), Vec2(1, 0), Vec2(0, 1)};
  CHECK(triangle_intersection_area(unit, unit) == Approx(0.5).epsilon(1e-15));
  const Tri far = {Vec2(5, 5), Vec2(6, 5), Vec2(5, 6)};
  CHECK(triangle_intersection_area(unit, far) == 0);
  // Only an edge in common: no area.
  const Tri beside = {Vec2(1, 0), Vec2(1, 1), Vec2(0, 1)};
  CHECK(std::abs(triangle_intersection_area(unit, beside)) < 1e-15);
  // The half-size copy in the corner lies inside.
  const Tri small = {Vec2(0, 0), Vec2(0.5, 0), Vec2(0, 0.5)};
  CHECK(triangle_intersection_area(unit, small) == Approx(0.125).epsilon(1e-15));
  CHECK(triangle_intersection_area(small, unit) == Approx(0.125).epsilon(1e-15));
  // The unit square's two halves the other way: a quarter of the square each way.
  const Tri other = {Vec2(0, 0), Vec2(1, 0), Vec2(1, 1)};
  CHECK(triangle_intersection_area(unit, other) == Approx(0.25).epsilon(1e-15));
}

TEST_CASE("triangle intersection area: symmetric, bounded, matches sampling", "[geometry]") {
  Random r(33);
  for (int i = 0; i < 30; ++i) {
    Tri a, b;
    for (Vec2& v : a) v = Vec2(r.uniform(-1.5, 1.5), r.uniform(-1.5, 1.5));
    for (Vec2& v : b) v = Vec2(r.uniform(-1.5, 1.5), r.uniform(-1.5, 1.5));
    if (area(a) < 0) std::swap(a[1], a[2]);
    if (area(b) < 0) std::swap(b[1], b[2]);
    const double x = triangle_intersection_area(a, b);
    CHECK(x >= -1e-12);
    CHECK(x <= std::min(area(a), area(b)) + 1e-12);
    CHECK(x == Approx(triangle_intersection_area(b, a)).margin(1e-12));
    CHECK(x == Approx(sampled_overlap(a, b)).margin(0.02));
  }
}
