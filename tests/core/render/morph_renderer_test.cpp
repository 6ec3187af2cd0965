// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/render/morph_renderer.h"

#include <catch2/catch.hpp>
#include <cmath>

#include "core/errors.h"
#include "core/interpolation/arap_interpolator.h"
#include "core/interpolation/frame_quality.h"
#include "core/render/parallel_frames.h"
#include "core/render/render_test_support.h"
#include "core/triangulation/check_helpers.h"
#include "core/triangulation/compatible_triangulation.h"

using namespace morphkit;

namespace {

// The view that puts mesh point (c, r) on the centre of pixel (c, r) of a w by h picture.
RenderOptions identity_view(int w, int h) {
  RenderOptions o;
  o.width = w, o.height = h;
  o.view = {-0.5, -0.5, w - 0.5, h - 0.5};
  return o;
}

// A target mesh: the grid turned by 30 degrees, scaled 0.8, about the picture centre.
Points2 turned(const Points2& V, double cx, double cy) {
  Points2 T = V;
  const double c = 0.8 * std::cos(0.52), s = 0.8 * std::sin(0.52);
  for (Eigen::Index i = 0; i < V.rows(); ++i) {
    const double x = V(i, 0) - cx, y = V(i, 1) - cy;
    T.row(i) << cx + c * x - s * y, cy + s * x + c * y;
  }
  return T;
}

}  // namespace

TEST_CASE("morph renderer: t = 0 shows the source image and t = 1 the target (PSNR >= 40 dB)",
          "[render]") {
  const auto [S, F] = test::jittered_grid(10, 12, 100, 0.3, 3);
  const Points2 T = turned(S, 62, 62);
  const RgbaImage source = test::detailed_texture(128, 128, 1);
  const RgbaImage target = test::detailed_texture(128, 128, 2);
  RenderOptions o = identity_view(128, 128);
  o.fill = Fill::texture, o.source_image = &source, o.target_image = &target;
  const MorphRenderer r(F, S, T, {}, o);
  for (const double t : {0.0, 1.0}) {
    const RgbaImage frame = r.render(t == 0 ? S : T, t);
    const RgbaImage& expected = t == 0 ? source : target;
    const test::UnionInterior inside(t == 0 ? S : T, F);
    const double db =
        test::psnr(frame, expected, [&](int x, int y) { return inside(x + 0.5, y + 0.5); });
    INFO("t = " << t << ": PSNR " << db << " dB");
    CHECK(db >= 40);
    // The same image one pixel to the right fails it: the check sees a convention error.
    RgbaImage shifted = expected;
    for (int y = 0; y < 128; ++y)
      for (int x = 1; x < 128; ++x) shifted.set(x, y, expected.at(x - 1, y));
    CHECK(test::psnr(frame, shifted, [&](int x, int y) { return inside(x + 0.5, y + 0.5); }) < 30);
  }
}

TEST_CASE("morph renderer: t blends (1 - t) source + t target", "[render]") {
  const auto [S, F] = test::jittered_grid(4, 10, 40, 0.2, 5);
  const RgbaImage black(64, 64, {0, 0, 0, 255}), white(64, 64, {200, 100, 40, 255});
  RenderOptions o = identity_view(64, 64);
  o.fill = Fill::texture, o.source_image = &black, o.target_image = &white;
  const RgbaImage frame = MorphRenderer(F, S, S, {}, o).render(S, 0.25);
  CHECK(frame.at(30, 30) == Rgba8{50, 25, 10, 255});
}

TEST_CASE("morph renderer: no crack and no seam at any frame of the corpus", "[render][slow]") {
  // Flat colour: every pixel inside the union of the frame's triangles is opaque and exactly the
  // fill colour. A smooth texture: no interior pixel stands out from its four neighbours (a
  // seam drawn twice or missed would be darker or brighter than both sides).
  const RgbaImage ramp = test::smooth_texture(256, 256);
  int frames = 0, pixels = 0;
  for (const test::CorpusCase& c :
       test::read_corpus(std::string(MORPHKIT_TESTDATA_DIR) + "/polygons/corpus.txt")) {
    const CompatibleMesh mesh = compatible_triangulation(c.source, c.target);
    const ArapInterpolator arap(mesh);
    for (const double t : {0.0, 0.3, 0.5, 0.8, 1.0}) {
      const Points2 V = arap.evaluate(t);
      if (frame_quality(mesh.source, V, mesh.triangles).inverted > 0) continue;
      RenderOptions o;
      o.width = o.height = 160;
      o.view = fit_view_box({&V}, 160, 160, 0.05);
      o.color = {90, 140, 200, 255};
      const RgbaImage flat =
          MorphRenderer(mesh.triangles, mesh.source, mesh.target, {}, o).render(V, t);
      // The same frame in picture coordinates, for the inside test.
      Points2 P = V;
      for (Eigen::Index i = 0; i < P.rows(); ++i) {
        P(i, 0) = (V(i, 0) - o.view.x0) * 160 / (o.view.x1 - o.view.x0);
        P(i, 1) = (V(i, 1) - o.view.y0) * 160 / (o.view.y1 - o.view.y0);
      }
      const test::UnionInterior inside(P, mesh.triangles);
      // Texture: the ramp stretched over each end mesh's bounding box.
      RenderOptions tex = o;
      const auto box = [&](const Points2& M, double& sx, double& sy, Points2& moved) {
        moved = M;
        const Eigen::RowVector2d lo = M.colwise().minCoeff(), hi = M.colwise().maxCoeff();
        for (Eigen::Index i = 0; i < M.rows(); ++i) moved.row(i) = M.row(i) - lo;
        sx = 255.0 / (hi.x() - lo.x() + 1), sy = 255.0 / (hi.y() - lo.y() + 1);
      };
      Points2 S0, T0;
      box(mesh.source, tex.source_scale_x, tex.source_scale_y, S0);
      box(mesh.target, tex.target_scale_x, tex.target_scale_y, T0);
      tex.fill = Fill::texture, tex.source_image = &ramp, tex.target_image = &ramp;
      const RgbaImage smooth = MorphRenderer(mesh.triangles, S0, T0, {}, tex).render(V, t);
      for (int y = 1; y + 1 < 160; ++y) {
        for (int x = 1; x + 1 < 160; ++x) {
          if (!inside(x + 0.5, y + 0.5)) continue;
          INFO(c.name << " t = " << t << " pixel " << x << "," << y);
          REQUIRE(flat.at(x, y) == o.color);
          ++pixels;
          if (!(inside(x - 0.5, y + 0.5) && inside(x + 1.5, y + 0.5) && inside(x + 0.5, y - 0.5) &&
                inside(x + 0.5, y + 1.5))) {
            continue;
          }
          const Rgba8 p = smooth.at(x, y);
          REQUIRE(p.a == 255);
          for (int q = 0; q < 3; ++q) {
            const auto ch = [&](Rgba8 v) { return q == 0 ? v.r : q == 1 ? v.g : v.b; };
            const double mean = (ch(smooth.at(x - 1, y)) + ch(smooth.at(x + 1, y)) +
                                 ch(smooth.at(x, y - 1)) + ch(smooth.at(x, y + 1))) /
                                4.0;
            // Neighbours on a linear ramp average to the centre; allow for the ramp's own
            // steps and the shape's stretch, far below what a seam (0 or 2x coverage) gives.
            REQUIRE(std::abs(ch(p) - mean) <= 12);
          }
        }
      }
      ++frames;
    }
  }
  CHECK(frames >= 30);
  CHECK(pixels > 100000);
}

TEST_CASE("morph renderer: larger depth is drawn in front", "[render]") {
  // Two overlapping triangles: the one with the larger depth shows where they overlap.
  Points2 V(6, 2);
  V << 4, 4, 28, 4, 4, 28, 8, 8, 30, 8, 8, 30;
  Triangles F(2, 3);
  F << 0, 1, 2, 3, 4, 5;
  RenderOptions o = identity_view(32, 32);
  o.fill = Fill::color_by, o.color_by = ColorBy::depth, o.value_lo = 0, o.value_hi = 1;
  for (const double front : {0.0, 1.0}) {
    Eigen::VectorXd depth(2);
    depth << front, 1 - front;
    const RgbaImage img = MorphRenderer(F, V, V, TriangleLayers{depth, {}, {}}, o).render(V, 0);
    // The colour is the depth: the triangle of depth 1 must be the one on top.
    CHECK(img.at(12, 12) == colormap(ColorScale::sequential, 1));
    CHECK(img.at(12, 12) != colormap(ColorScale::sequential, 0));
  }
}

TEST_CASE("morph renderer: y up mirrors the picture", "[render]") {
  Points2 V(3, 2);
  V << 0, 0, 10, 0, 10, 3;  // a strip along y = 0
  Triangles F(1, 3);
  F << 0, 1, 2;
  RenderOptions o;
  o.width = o.height = 20, o.view = {0, 0, 10, 10};
  const RgbaImage down = MorphRenderer(F, V, V, {}, o).render(V, 0);
  o.y_up = true;
  const RgbaImage up = MorphRenderer(F, V, V, {}, o).render(V, 0);
  CHECK(down.at(18, 1).a == 255);  // y down: the strip at the top
  CHECK(down.at(18, 18).a == 0);
  CHECK(up.at(18, 18).a == 255);  // y up: at the bottom
  CHECK(up.at(18, 1).a == 0);
}

TEST_CASE("morph renderer: deterministic, whatever the thread count", "[render]") {
  const auto [S, F] = test::jittered_grid(12, 8, 110, 0.3, 9);
  const Points2 T = turned(S, 64, 64);
  const RgbaImage source = test::detailed_texture(128, 128, 4);
  RenderOptions o = identity_view(128, 128);
  o.fill = Fill::texture, o.source_image = &source, o.target_image = &source, o.wireframe = true;
  const MorphRenderer r(F, S, T, {}, o);
  const auto render_all = [&](int threads) {
    std::vector<RgbaImage> out(8);
    std::vector<CoverageCanvas> canvases(threads, CoverageCanvas(128, 128));
    parallel_frames(8, threads, [&](int i, int w) {
      const double t = i / 7.0;
      r.render((1 - t) * S + t * T, t, {}, out[i], canvases[w]);
    });
    return out;
  };
  const std::vector<RgbaImage> one = render_all(1), two = render_all(2), again = render_all(2);
  for (int i = 0; i < 8; ++i) {
    CHECK(one[i].pixels == two[i].pixels);
    CHECK(two[i].pixels == again[i].pixels);
  }
  CHECK(one[0].pixels != one[7].pixels);
}

TEST_CASE("morph renderer: refuses an image that does not cover its mesh", "[render]") {
  const auto [S, F] = test::jittered_grid(3, 0, 100, 0, 1);
  const RgbaImage small(64, 64);
  RenderOptions o = identity_view(128, 128);
  o.fill = Fill::texture, o.source_image = &small;
  CHECK_THROWS_AS(MorphRenderer(F, S, S, {}, o), InvalidInput);
  o.source_scale_x = o.source_scale_y = 0.5;  // the image is the mesh's frame at half size
  CHECK_NOTHROW(MorphRenderer(F, S, S, {}, o));
  o.fill = Fill::texture, o.source_image = nullptr;
  CHECK_THROWS_AS(MorphRenderer(F, S, S, {}, o), InvalidInput);
}

TEST_CASE("morph renderer: colour by distortion and rotation", "[render]") {
  Points2 S(3, 2), D(3, 2);
  S << 0, 0, 10, 0, 0, 10;
  D << 0, 0, 20, 0, 0, 10;  // stretched twice along x: sigma_1 / sigma_2 = 2
  Triangles F(1, 3);
  F << 0, 1, 2;
  const Eigen::VectorXd v = triangle_values(ColorBy::distortion, S, D, F, {}, {});
  CHECK(v[0] == Approx(2));
  CHECK(triangle_values(ColorBy::distortion, S, 3 * S, F, {}, {})[0] == Approx(1));
  CHECK_THROWS_AS(triangle_values(ColorBy::rotation, S, D, F, {}, {}), InvalidInput);
  RenderOptions o;
  o.width = o.height = 32, o.view = {-1, -1, 21, 21};
  o.fill = Fill::color_by, o.color_by = ColorBy::rotation, o.value_hi = 1;
  Eigen::VectorXd rot(1);
  rot << 1.0;
  const RgbaImage img = MorphRenderer(F, S, D, {}, o).render(D, 0.5, rot);
  CHECK(img.at(4, 4) == colormap(ColorScale::diverging, 1));
}

TEST_CASE("fit view box: holds every frame with the picture's aspect ratio", "[render]") {
  Points2 A(2, 2), B(2, 2);
  A << 0, 0, 10, 5;
  B << -4, 1, 2, 2;
  const ViewBox v = fit_view_box({&A, &B}, 200, 100, 0.1);
  CHECK(v.x0 < -4);
  CHECK(v.x1 > 10);
  CHECK((v.x1 - v.x0) / (v.y1 - v.y0) == Approx(2));
  CHECK((v.x1 - v.x0) == Approx(14 * 1.2));
  CHECK_THROWS_AS(fit_view_box({}, 10, 10, 0), InvalidInput);
}

TEST_CASE("parallel frames: each frame once; the lowest failing frame's error", "[render]") {
  std::vector<int> seen(50, 0);
  parallel_frames(50, 3, [&](int i, int) { ++seen[i]; });
  CHECK(std::count(seen.begin(), seen.end(), 1) == 50);
  try {
    parallel_frames(20, 2, [](int i, int) {
      if (i == 3 || i == 0) throw InvalidInput("frame " + std::to_string(i));
    });
    FAIL("no exception");
  } catch (const InvalidInput& e) {
    CHECK(std::string(e.what()) == "frame 0");
  }
}
