// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/render/coverage_canvas.h"

#include <catch2/catch.hpp>

#include "core/errors.h"
#include "core/render/render_test_support.h"

using namespace morphkit;

namespace {

void fill(CoverageCanvas& canvas, const Points2& V, const Triangles& F, Eigen::Index f,
          float grey = 255) {
  const double p[3][2] = {{V(F(f, 0), 0), V(F(f, 0), 1)},
                          {V(F(f, 1), 0), V(F(f, 1), 1)},
                          {V(F(f, 2), 0), V(F(f, 2), 1)}};
  canvas.fill_triangle(p[0], p[1], p[2],
                       [&](int, int, float* c) { c[0] = c[1] = c[2] = grey, c[3] = 255; });
}

}  // namespace

TEST_CASE("coverage canvas: triangles sharing edges and vertices own every sample exactly once",
          "[render]") {
  // Each triangle on its own canvas: summing their coverage counts each sample as often as it
  // was claimed, so a crack shows as < 16 and a double claim as > 16 inside the union.
  for (unsigned seed = 1; seed <= 6; ++seed) {
    // Offset 3.125 with cells of 6 pixels and no jitter puts every vertex, and so every edge,
    // through sample points: there the tie rule alone decides.
    for (const double offset : {3.125, 3.37, 4.5}) {
      const bool aligned = offset == 3.125;
      const auto [V, F] =
          test::jittered_grid(6, offset, aligned ? 36 : 40, aligned || seed % 2 ? 0.0 : 0.3, seed);
      std::vector<int> total(48 * 48, 0);
      for (Eigen::Index f = 0; f < F.rows(); ++f) {
        CoverageCanvas one(48, 48);
        fill(one, V, F, f);
        for (int r = 0; r < 48; ++r)
          for (int c = 0; c < 48; ++c) total[r * 48 + c] += one.coverage(c, r);
      }
      const test::UnionInterior inside(V, F);
      int checked = 0;
      for (int r = 0; r < 48; ++r) {
        for (int c = 0; c < 48; ++c) {
          INFO("seed " << seed << " offset " << offset << " pixel " << c << "," << r);
          REQUIRE(total[r * 48 + c] <= 16);
          if (!inside(c + 0.5, r + 0.5)) continue;
          REQUIRE(total[r * 48 + c] == 16);
          ++checked;
        }
      }
      CHECK(checked > 1000);
    }
  }
}

TEST_CASE("coverage canvas: an interior of shared edges resolves to the exact fill colour",
          "[render]") {
  const auto [V, F] = test::jittered_grid(8, 2.25, 60, 0.35, 7);
  CoverageCanvas canvas(64, 64);
  for (Eigen::Index f = 0; f < F.rows(); ++f) fill(canvas, V, F, f, 100);
  RgbaImage out;
  canvas.resolve(out);
  const test::UnionInterior inside(V, F);
  for (int r = 0; r < 64; ++r) {
    for (int c = 0; c < 64; ++c) {
      if (inside(c + 0.5, r + 0.5)) REQUIRE(out.at(c, r) == Rgba8{100, 100, 100, 255});
    }
  }
  CHECK(out.at(0, 0) == Rgba8{0, 0, 0, 0});  // outside: transparent
}

TEST_CASE("coverage canvas: boundary pixels are anti-aliased by area", "[render]") {
  // A square from x = 2.5 to 10.5: the columns 2 and 10 are half covered.
  CoverageCanvas canvas(16, 16);
  const double a[2] = {2.5, 2}, b[2] = {10.5, 2}, c[2] = {10.5, 12}, d[2] = {2.5, 12};
  const auto white = [](int, int, float* p) { p[0] = p[1] = p[2] = p[3] = 255; };
  canvas.fill_triangle(a, b, c, white);
  canvas.fill_triangle(a, c, d, white);
  CHECK(canvas.coverage(2, 5) == 8);
  CHECK(canvas.coverage(10, 5) == 8);
  CHECK(canvas.coverage(5, 5) == 16);
  CHECK(canvas.coverage(1, 5) == 0);
  RgbaImage over;
  canvas.resolve(over, {0, 0, 0, 255});
  CHECK(over.at(2, 5).r == 128);  // half white over black
  CHECK(over.at(5, 5).r == 255);
}

TEST_CASE("coverage canvas: earlier triangles keep their samples (front to back)", "[render]") {
  CoverageCanvas canvas(8, 8);
  const double a[2] = {0, 0}, b[2] = {8, 0}, c[2] = {0, 8}, d[2] = {8, 8};
  canvas.fill_triangle(a, b, c, [](int, int, float* p) { p[0] = p[3] = 255, p[1] = p[2] = 0; });
  canvas.fill_triangle(a, d, c, [](int, int, float* p) { p[2] = p[3] = 255, p[0] = p[1] = 0; });
  RgbaImage out;
  canvas.resolve(out);
  CHECK(out.at(1, 2) == Rgba8{255, 0, 0, 255});  // in both: the first one drawn shows
  CHECK(out.at(1, 7) == Rgba8{0, 0, 255, 255});  // only in the second
}

TEST_CASE("coverage canvas: degenerate and non-finite triangles draw nothing", "[render]") {
  CoverageCanvas canvas(8, 8);
  const double a[2] = {0, 0}, b[2] = {4, 4}, c[2] = {8, 8}, nan[2] = {NAN, 1};
  int calls = 0;
  const auto count = [&](int, int, float* p) { ++calls, p[0] = p[1] = p[2] = p[3] = 255; };
  canvas.fill_triangle(a, b, c, count);
  canvas.fill_triangle(a, nan, c, count);
  CHECK(calls == 0);
  CHECK_THROWS_AS(CoverageCanvas(0, 4), InvalidInput);
}
