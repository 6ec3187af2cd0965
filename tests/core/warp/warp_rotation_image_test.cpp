// SPDX-License-Identifier: GPL-3.0-or-later
// Image-level check of "a pure rotation of all controls warps the image by exactly that motion"
// (issue 9): a textured picture deformed by WarpMorph::render_image with every control rotated
// by 20 degrees about the image centre is compared, away from the borders, with the same picture
// rotated directly, each output pixel sampled by the project's own bilinear sampler
// (sample_bilinear) at the exactly rotated position. The maps are exact for a rigid motion (MLS
// at every grid node and so, piecewise linearly, everywhere; Beier-Neely at every point), so the
// images may differ only by float rounding of the sample positions: at most 1 level of 255.
#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "core/render/premultiplied_texture.h"
#include "core/warp/warp_morph.h"

using namespace morphkit;

namespace {

constexpr int kSize = 128;
constexpr double kCentre = (kSize - 1) / 2.0;
const double kAngle = 20.0 * std::acos(-1.0) / 180.0;

// Smooth gradients and an antialiased checkerboard (period 16 pixels, soft edges), opaque.
RgbaImage textured() {
  RgbaImage img(kSize, kSize);
  const double k = 2 * std::acos(-1.0) / 16;
  for (int y = 0; y < kSize; ++y) {
    for (int x = 0; x < kSize; ++x) {
      const double checker = std::tanh(3 * std::sin(k * x) * std::sin(k * y));
      img.set(x, y,
              {static_cast<std::uint8_t>(std::lround(127.5 + 110 * checker)),
               static_cast<std::uint8_t>(std::lround(20 + 1.6 * x)),
               static_cast<std::uint8_t>(std::lround(235 - 1.2 * y - 0.3 * x)), 255});
    }
  }
  return img;
}

Eigen::Vector2d rotate(const Eigen::Vector2d& p, double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  const Eigen::Vector2d d = p - Eigen::Vector2d(kCentre, kCentre);
  return Eigen::Vector2d(kCentre + c * d.x() - s * d.y(), kCentre + s * d.x() + c * d.y());
}

Points2 rotated(const Points2& P) {
  Points2 R(P.rows(), 2);
  for (Eigen::Index i = 0; i < P.rows(); ++i) {
    R.row(i) = rotate(P.row(i).transpose(), kAngle).transpose();
  }
  return R;
}

// Largest channel difference between `warped` and the image rotated directly, over the output
// pixels whose rotated-back position lies at least `border` pixels inside the image.
int max_difference_to_rotation(const RgbaImage& image, const RgbaImage& warped, double border,
                               int& compared) {
  const PremultipliedTexture tex = premultiplied_texture(image, "test");
  int worst = 0;
  compared = 0;
  for (int r = 0; r < kSize; ++r) {
    for (int c = 0; c < kSize; ++c) {
      const Eigen::Vector2d src = rotate(Eigen::Vector2d(c, r), -kAngle);
      if (src.x() < border || src.y() < border || src.x() > kSize - 1 - border ||
          src.y() > kSize - 1 - border) {
        continue;
      }
      float s[4];
      sample_bilinear(tex, static_cast<float>(src.x()), static_cast<float>(src.y()), s);
      const Rgba8 w = warped.at(c, r);
      const int got[4] = {w.r, w.g, w.b, w.a};
      for (int q = 0; q < 4; ++q) {
        const long expect = q == 3 ? std::lround(s[3]) : std::lround(s[q] * 255.0f / s[3]);
        worst = std::max(worst, static_cast<int>(std::abs(got[q] - expect)));
      }
      ++compared;
    }
  }
  return worst;
}

}  // namespace

TEST_CASE("warp image: MLS with all controls rotated 20 degrees rotates the picture", "[warp]") {
  const RgbaImage img = textured();
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(20, kSize - 20);
  Points2 P(16, 2);
  for (Eigen::Index i = 0; i < P.rows(); ++i) P.row(i) << u(rng), u(rng);
  for (MlsVariant variant : {MlsVariant::rigid, MlsVariant::similarity, MlsVariant::affine}) {
    for (int step : {8, 3, 1}) {
      WarpMorphOptions o;
      o.method = WarpMethod::mls;
      o.mls.variant = variant;
      o.grid_step = step;
      const WarpMorph morph(img, img, P, P, o);
      int compared = 0;
      const int worst = max_difference_to_rotation(
          img, morph.render_image(true, rotated(P), kSize, kSize), 2.0, compared);
      INFO("variant " << static_cast<int>(variant) << ", grid " << step);
      CHECK(compared > kSize * kSize / 2);
      CHECK(worst <= 1);
    }
  }
}

TEST_CASE("warp image: Beier-Neely with all segments rotated 20 degrees rotates the picture",
          "[warp]") {
  const RgbaImage img = textured();
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> u(20, kSize - 20), d(-25, 25);
  Points2 L(12, 2);  // 6 segments
  for (Eigen::Index k = 0; 2 * k < L.rows(); ++k) {
    L.row(2 * k) << u(rng), u(rng);
    L.row(2 * k + 1) << L(2 * k, 0) + d(rng), L(2 * k, 1) + d(rng) + 30;
  }
  for (int step : {8, 1}) {
    WarpMorphOptions o;
    o.method = WarpMethod::beier_neely;
    o.grid_step = step;
    const WarpMorph morph(img, img, L, L, o);
    int compared = 0;
    const int worst = max_difference_to_rotation(
        img, morph.render_image(true, rotated(L), kSize, kSize), 2.0, compared);
    INFO("grid " << step);
    CHECK(compared > kSize * kSize / 2);
    CHECK(worst <= 1);
  }
}

TEST_CASE("warp image: render_image on the frame controls is render at t = 0 and t = 1", "[warp]") {
  const RgbaImage img = textured();
  Points2 P(5, 2);
  P << 30, 30, 100, 34, 90, 96, 36, 88, 64, 60;
  const WarpMorph morph(img, img, P, rotated(P));
  const RgbaImage r0 = morph.render(0, kSize, kSize),
                  i0 = morph.render_image(true, P, kSize, kSize);
  const RgbaImage r1 = morph.render(1, kSize, kSize);
  const RgbaImage i1 = morph.render_image(false, rotated(P), kSize, kSize);
  CHECK(r0.pixels == i0.pixels);
  CHECK(r1.pixels == i1.pixels);
  CHECK(r0.pixels == img.pixels);  // the identity at either end
  Points2 wrong(4, 2);
  wrong.setZero();
  CHECK_THROWS(morph.render_image(true, wrong, kSize, kSize));
}
