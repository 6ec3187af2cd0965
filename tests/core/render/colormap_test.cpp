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
  CHECK(colormap(ColorScale::diverging, 0) == Rgba8{255, 255, 255, 255});
  CHECK(colormap(ColorScale::diverging, 1) == Rgba8{255, 38, 38, 255});  // 255 * 0.15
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

TEST_CASE("colormap: the diverging scale is symmetric and fades monotonically", "[render]") {
  Rgba8 previous = colormap(ColorScale::diverging, 0);
  for (int k = 1; k <= 200; ++k) {
    const double s = k / 200.0;
    const Rgba8 pos = colormap(ColorScale::diverging, s), neg = colormap(ColorScale::diverging, -s);
    INFO("s " << s);
    CHECK(pos.r == 255);
    CHECK(pos.g == pos.b);
    CHECK(pos.g <= previous.g);
    CHECK(neg == Rgba8{pos.b, pos.g, pos.r, 255});  // red and blue swapped
    previous = pos;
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
