// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/warp/warp_morph.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "core/errors.h"

using namespace morphkit;

namespace {

// A smooth opaque test picture with structure in both directions.
RgbaImage pattern(int w, int h, int seed) {
  RgbaImage img(w, h);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      img.set(x, y,
              {static_cast<std::uint8_t>(128 + 100 * std::sin(0.21 * x + seed)),
               static_cast<std::uint8_t>(128 + 100 * std::cos(0.17 * y - 0.05 * x)),
               static_cast<std::uint8_t>((x * 3 + y * 5 + seed * 40) % 256), 255});
    }
  }
  return img;
}

int max_difference(const RgbaImage& a, const RgbaImage& b, int x0, int y0, int x1, int y1,
                   int dx = 0, int dy = 0) {
  int worst = 0;
  for (int y = y0; y < y1; ++y) {
    for (int x = x0; x < x1; ++x) {
      const Rgba8 p = a.at(x, y), q = b.at(x + dx, y + dy);
      worst = std::max({worst, std::abs(p.r - q.r), std::abs(p.g - q.g), std::abs(p.b - q.b),
                        std::abs(p.a - q.a)});
    }
  }
  return worst;
}

Points2 controls(WarpMethod method) {
  Points2 C(method == WarpMethod::mls ? 20 : 8, 2);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(8, 56);
  for (Eigen::Index i = 0; i < C.rows(); ++i) C.row(i) << u(rng), u(rng);
  return C;
}

}  // namespace

TEST_CASE("warp morph: unmoved controls and equal images reproduce the image at every t",
          "[warp]") {
  const RgbaImage img = pattern(64, 48, 1);
  for (WarpMethod method : {WarpMethod::beier_neely, WarpMethod::mls}) {
    const Points2 C = controls(method);
    const WarpMorph morph(img, img, C, C, {method, {}, {}});
    for (double t : {0.0, 0.3, 1.0}) {
      CHECK(max_difference(morph.render(t, 64, 48), img, 0, 0, 64, 48) == 0);
    }
  }
}

TEST_CASE("warp morph: t = 0 shows the source image and t = 1 the target", "[warp]") {
  const RgbaImage a = pattern(64, 64, 1), b = pattern(64, 64, 2);
  for (WarpMethod method : {WarpMethod::beier_neely, WarpMethod::mls}) {
    Points2 S = controls(method), T = S;
    T.col(0).array() += 3.0;
    T(1, 1) += 4;
    const WarpMorph morph(a, b, S, T, {method, {}, {}});
    CHECK(max_difference(morph.render(0, 64, 64), a, 0, 0, 64, 64) == 0);
    CHECK(max_difference(morph.render(1, 64, 64), b, 0, 0, 64, 64) == 0);
  }
}

TEST_CASE("warp morph: translated controls translate the image by exactly that motion", "[warp]") {
  // Source and target are the same picture shifted by (6, -4) pixels: the morph is that shift,
  // so each frame at t is the source moved by t * (6, -4) (checked at whole pixel shifts).
  const RgbaImage big = pattern(80, 80, 3);
  RgbaImage a(64, 64), b(64, 64);
  for (int y = 0; y < 64; ++y) {
    for (int x = 0; x < 64; ++x)
      a.set(x, y, big.at(x + 8, y + 8)), b.set(x, y, big.at(x + 2, y + 12));
  }
  for (WarpMethod method : {WarpMethod::beier_neely, WarpMethod::mls}) {
    const Points2 S = controls(method);
    Points2 T = S;
    T.col(0).array() += 6, T.col(1).array() -= 4;
    WarpMorphOptions o;
    o.method = method;
    const WarpMorph morph(a, b, S, T, o);
    const RgbaImage half = morph.render(0.5, 64, 64);
    // Frame point x samples a at x - (3, -2) and b at x + (3, -2): both show big at x + (5, 10).
    for (int y = 4; y < 58; ++y) {
      for (int x = 4; x < 58; ++x) {
        const Rgba8 p = half.at(x, y), q = big.at(x + 5, y + 10);
        CHECK(std::abs(p.r - q.r) + std::abs(p.g - q.g) + std::abs(p.b - q.b) <= 3);
      }
    }
  }
}

TEST_CASE("warp morph: grid evaluation stays within a pixel of the exact warp", "[warp]") {
  const RgbaImage a = pattern(64, 64, 1), b = pattern(64, 64, 2);
  Points2 S = controls(WarpMethod::mls), T = S;
  std::mt19937 rng(9);
  std::normal_distribution<double> n(0, 3);
  for (Eigen::Index i = 0; i < T.rows(); ++i) T(i, 0) += n(rng), T(i, 1) += n(rng);
  WarpMorphOptions exact;
  exact.grid_step = 1;
  const RgbaImage e = WarpMorph(a, b, S, T, exact).render(0.5, 64, 64);
  const RgbaImage g = WarpMorph(a, b, S, T, {}).render(0.5, 64, 64);
  long total = 0;
  for (std::size_t i = 0; i < e.pixels.size(); ++i) total += std::abs(e.pixels[i] - g.pixels[i]);
  CHECK(static_cast<double>(total) / e.pixels.size() < 8.0);
}

TEST_CASE("warp morph: bad controls and sizes are rejected", "[warp]") {
  const RgbaImage a = pattern(16, 16, 1);
  Points2 seg(2, 2), flipped(2, 2);
  seg << 2, 2, 10, 2;
  flipped << 12, 2, 4, 2;
  CHECK_THROWS_WITH(WarpMorph(a, a, seg, flipped, {WarpMethod::beier_neely, {}, {}}),
                    Catch::Contains("opposite way"));
  Points2 two(2, 2);
  two << 1, 1, 5, 5;
  WarpMorphOptions affine;
  affine.mls.variant = MlsVariant::affine;
  CHECK_THROWS_WITH(WarpMorph(a, a, two, two, affine), Catch::Contains("at least 3"));
  CHECK_THROWS_AS(WarpMorph(RgbaImage(), a, two, two), InvalidInput);
  CHECK_THROWS_AS(WarpMorph(a, a, two, two).render(0.5, 0, 10), InvalidInput);
}

TEST_CASE("warp morph: MLS frames are the same with and without precomputed coefficients",
          "[warp]") {
  const RgbaImage a = pattern(64, 48, 1), b = pattern(64, 48, 2);
  Points2 S = controls(WarpMethod::mls), T = S;
  std::mt19937 rng(11);
  std::normal_distribution<double> n(0, 4);
  for (Eigen::Index i = 0; i < T.rows(); ++i) T(i, 0) += n(rng), T(i, 1) += n(rng);
  for (MlsVariant variant : {MlsVariant::affine, MlsVariant::similarity, MlsVariant::rigid}) {
    WarpMorphOptions with, without;
    with.mls.variant = without.mls.variant = variant;
    without.precompute = false;
    const WarpMorph m1(a, b, S, T, with), m2(a, b, S, T, without);
    for (double t : {0.2, 0.7}) {
      CHECK(max_difference(m1.render(t, 64, 48), m2.render(t, 64, 48), 0, 0, 64, 48) == 0);
      CHECK(max_difference(m1.render(t, 32, 24), m2.render(t, 32, 24), 0, 0, 32, 24) == 0);
    }
  }
}

TEST_CASE("warp morph: MLS control points land on the frame controls", "[warp]") {
  // A dot at each source control point must appear at the frame control point c(t): the
  // backward map of the frame takes c_i(t) to the control point of each image.
  RgbaImage a(64, 64, Rgba8{255, 255, 255, 255});
  Points2 S(4, 2), T(4, 2);
  S << 16, 16, 48, 16, 48, 48, 16, 48;
  T << 20, 14, 46, 20, 44, 50, 12, 44;
  for (Eigen::Index i = 0; i < 4; ++i) {
    a.set(static_cast<int>(S(i, 0)), static_cast<int>(S(i, 1)), {0, 0, 0, 255});
  }
  WarpMorphOptions o;
  o.grid_step = 1;  // nodes on every pixel, so the control points are nodes
  const WarpMorph moving(a, RgbaImage(64, 64, Rgba8{255, 255, 255, 255}), S, T, o);
  const RgbaImage f = moving.render(0.0, 64, 64);
  for (Eigen::Index i = 0; i < 4; ++i) {
    CHECK(f.at(static_cast<int>(S(i, 0)), static_cast<int>(S(i, 1))).r == 0);
  }
  // At t = 0.5 the frame controls are midpoints; with whole-pixel midpoints the dot is exact.
  Points2 T2 = S;
  T2.col(0).array() += 6;
  T2(0, 1) += 4, T2(2, 1) -= 2;
  const WarpMorph half(a, RgbaImage(64, 64, Rgba8{255, 255, 255, 255}), S, T2, o);
  const RgbaImage h = half.render(0.5, 64, 64);
  for (Eigen::Index i = 0; i < 4; ++i) {
    const Eigen::RowVector2d c = 0.5 * (S.row(i) + T2.row(i));
    // the source contributes with weight 0.5 over a white target: 127 or 128
    CHECK(h.at(static_cast<int>(c(0)), static_cast<int>(c(1))).r <= 128);
  }
}
