// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/render/premultiplied_texture.h"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "core/errors.h"
#include "core/render/render_test_support.h"

using morphkit::premultiplied_texture;
using morphkit::PremultipliedTexture;
using morphkit::RgbaImage;
using morphkit::sample_bilinear;

TEST_CASE("premultiplied_texture: known texels and the sampling limits", "[render]") {
  RgbaImage img(3, 2, {10, 20, 30, 255});
  img.set(1, 0, {200, 100, 50, 128});
  img.set(2, 1, {255, 255, 255, 0});
  const PremultipliedTexture t = premultiplied_texture(img, "texture");
  CHECK(t.width == 3);
  CHECK(t.height == 2);
  CHECK(t.max_u == 2.0f);
  CHECK(t.max_v == 1.0f);
  CHECK(t.last_x == 1);
  CHECK(t.last_y == 0);
  CHECK(t.step_x == 4);
  CHECK(t.step_y == 12);
  auto texel = [&](int x, int y, int q) { return static_cast<int>(t.texels[4 * (y * 3 + x) + q]); };
  // Rounded c * a / 255: 200 * 128 / 255 = 100.4, 100 * 128 / 255 = 50.2, 50 * 128 / 255 = 25.1.
  CHECK(texel(1, 0, 0) == 100);
  CHECK(texel(1, 0, 1) == 50);
  CHECK(texel(1, 0, 2) == 25);
  CHECK(texel(1, 0, 3) == 128);
  CHECK(texel(0, 0, 0) == 10);                             // opaque: unchanged
  for (int q = 0; q < 4; ++q) CHECK(texel(2, 1, q) == 0);  // transparent: black
}

TEST_CASE("premultiplied_texture: a single pixel samples as itself everywhere", "[render]") {
  const PremultipliedTexture t =
      premultiplied_texture(RgbaImage(1, 1, {40, 80, 120, 255}), "source");
  CHECK(t.step_x == 0);
  CHECK(t.step_y == 0);
  for (const float u : {-3.0f, 0.0f, 0.4f, 7.0f}) {
    float out[4];
    sample_bilinear(t, u, -u, out);
    CHECK(out[0] == 40.0f);
    CHECK(out[1] == 80.0f);
    CHECK(out[2] == 120.0f);
    CHECK(out[3] == 255.0f);
  }
}

TEST_CASE("sample_bilinear: texels at pixel centres, linear in between, clamped outside",
          "[render]") {
  std::mt19937 rng(11);
  for (int trial = 0; trial < 20; ++trial) {
    const int w = 1 + static_cast<int>(rng() % 20), h = 1 + static_cast<int>(rng() % 20);
    // A linear ramp per channel (opaque), which bilinear sampling reproduces inside.
    RgbaImage img(w, h);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x)
        img.set(x, y,
                {static_cast<std::uint8_t>(5 * x), static_cast<std::uint8_t>(7 * y),
                 static_cast<std::uint8_t>(2 * x + 3 * y), 255});
    const PremultipliedTexture t = premultiplied_texture(img, "texture");
    std::uniform_real_distribution<float> u(-2.0f, w + 1.0f), v(-2.0f, h + 1.0f);
    INFO("trial " << trial << ": " << w << " by " << h);
    for (int k = 0; k < 100; ++k) {
      const float su = u(rng), sv = v(rng);
      float out[4];
      sample_bilinear(t, su, sv, out);
      const float cu = std::clamp(su, 0.0f, w - 1.0f), cv = std::clamp(sv, 0.0f, h - 1.0f);
      CHECK(out[0] == Approx(5 * cu).margin(1e-3));
      CHECK(out[1] == Approx(7 * cv).margin(1e-3));
      CHECK(out[2] == Approx(2 * cu + 3 * cv).margin(1e-3));
      CHECK(out[3] == Approx(255).margin(1e-3));
    }
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        float out[4];
        sample_bilinear(t, static_cast<float>(x), static_cast<float>(y), out);
        CHECK(out[0] == 5.0f * x);
        CHECK(out[2] == 2.0f * x + 3.0f * y);
      }
  }
}

TEST_CASE("premultiplied_texture: an empty or inconsistent image throws InvalidInput", "[render]") {
  CHECK_THROWS_AS(premultiplied_texture(RgbaImage(), "source"), morphkit::InvalidInput);
  RgbaImage bad(4, 4);
  bad.pixels.resize(10);
  CHECK_THROWS_WITH(premultiplied_texture(bad, "target"), Catch::Contains("target"));
}
