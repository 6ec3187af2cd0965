// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/render/colormap.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <set>
#include <tuple>

#include "core/render/render_test_support.h"

using morphkit::colormap;
using morphkit::ColorScale;
using morphkit::Rgba8;

TEST_CASE("colormap: known colours at the ends and the middle of each scale", "[render]") {
  CHECK(colormap(ColorScale::diverging, 0) == Rgba8{210, 210, 210, 255});  // visible on white
  CHECK(colormap(ColorScale::diverging, 1) == Rgba8{255, 38, 38, 255});    // 255 * 0.15
  CHECK(colormap(ColorScale::diverging, -1) == Rgba8{38, 38, 255, 255});
  CHECK(colormap(ColorScale::sequential, 0) == Rgba8{68, 1, 84, 255});
  CHECK(colormap(ColorScale::sequential, 0.5) == Rgba8{33, 145, 140, 255});
  CHECK(colormap(ColorScale::sequential, 1) == Rgba8{253, 231, 37, 255});
  CHECK(colormap(ColorScale::sequential, 0.125) ==
        Rgba8{64, 42, 112, 255});  // halfway between stops
  CHECK(colormap(ColorScale::categorical, 0) == Rgba8{78, 121, 167, 255});
  CHECK(colormap(ColorScale::categorical, 9) == Rgba8{186, 176, 172, 255});
}

TEST_CASE("colormap: out of range values are clamped, NaN is grey", "[render]") {
  for (const ColorScale s :
       {ColorScale::diverging, ColorScale::sequential, ColorScale::categorical})
    CHECK(colormap(s, std::numeric_limits<double>::quiet_NaN()) == Rgba8{128, 128, 128, 255});
  CHECK(colormap(ColorScale::diverging, 7) == colormap(ColorScale::diverging, 1));
  CHECK(colormap(ColorScale::diverging, -7) == colormap(ColorScale::diverging, -1));
  CHECK(colormap(ColorScale::diverging, INFINITY) == colormap(ColorScale::diverging, 1));
  CHECK(colormap(ColorScale::sequential, -3) == colormap(ColorScale::sequential, 0));
  CHECK(colormap(ColorScale::sequential, 3) == colormap(ColorScale::sequential, 1));
  CHECK(colormap(ColorScale::categorical, -2) == colormap(ColorScale::categorical, 0));
}

TEST_CASE("colormap: categories repeat every 10 and are distinct within", "[render]") {
  std::set<std::tuple<int, int, int>> seen;
  for (int i = 0; i < 10; ++i) {
    const Rgba8 c = colormap(ColorScale::categorical, i);
    seen.insert({c.r, c.g, c.b});
    CHECK(colormap(ColorScale::categorical, i + 10) == c);
    CHECK(colormap(ColorScale::categorical, i + 0.3) == c);  // rounded to the nearest category
  }
  CHECK(seen.size() == 10);
}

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

TEST_CASE("colormap: the sequential scale is continuous and gets brighter", "[render]") {
  Rgba8 previous = colormap(ColorScale::sequential, 0);
  for (int k = 1; k <= 1000; ++k) {
    const Rgba8 c = colormap(ColorScale::sequential, k / 1000.0);
    INFO("s " << k / 1000.0);
    // The steepest stop-to-stop slope is 4 * 159 per unit: at most 1 per 1/1000 step, plus
    // rounding.
    CHECK(std::abs(c.r - previous.r) <= 2);
    CHECK(std::abs(c.g - previous.g) <= 2);
    CHECK(std::abs(c.b - previous.b) <= 2);
    CHECK(c.g >= previous.g);  // green rises along viridis
    CHECK(c.a == 255);
    previous = c;
  }
}
