// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/render/colormap.h"

#include <catch2/catch.hpp>

#include <cmath>

using morphkit::colormap;
using morphkit::ColorScale;
using morphkit::Rgba8;

// Regression: zero rotation was white, so the first frame of a --color-by rotation sheet (no
// rotation yet) was white on the white sheet and the source shape could not be seen.
TEST_CASE("colormap: diverging zero is a grey that shows on white") {
  const Rgba8 zero = colormap(ColorScale::diverging, 0.0);
  CHECK(zero.r == zero.g);
  CHECK(zero.g == zero.b);
  CHECK(zero.r <= 220);
  CHECK(zero.a == 255);
  CHECK_FALSE(zero == colormap(ColorScale::diverging, std::nan("")));  // NaN stays mid-grey
}

TEST_CASE("colormap: diverging ends are red and blue, each channel monotone towards them") {
  CHECK(colormap(ColorScale::diverging, 1.0) == Rgba8{255, 38, 38, 255});
  CHECK(colormap(ColorScale::diverging, -1.0) == Rgba8{38, 38, 255, 255});
  CHECK(colormap(ColorScale::diverging, 5.0) == colormap(ColorScale::diverging, 1.0));
  Rgba8 last_red = colormap(ColorScale::diverging, 0.0), last_blue = last_red;
  for (int i = 1; i <= 100; ++i) {
    const Rgba8 red = colormap(ColorScale::diverging, i / 100.0);
    const Rgba8 blue = colormap(ColorScale::diverging, -i / 100.0);
    CHECK(red.r >= last_red.r);
    CHECK(red.g <= last_red.g);
    CHECK(red.g == red.b);
    CHECK(blue.b >= last_blue.b);
    CHECK(blue.r <= last_blue.r);
    CHECK(blue.r == blue.g);
    CHECK(red.r == blue.b);  // symmetric about 0
    last_red = red, last_blue = blue;
  }
}
