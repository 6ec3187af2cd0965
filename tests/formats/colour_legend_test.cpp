// SPDX-License-Identifier: GPL-3.0-or-later
#include "formats/colour_legend.h"

#include <algorithm>
#include <catch2/catch.hpp>

using namespace morphkit;

namespace {

constexpr Rgba8 kClear{0, 0, 0, 0};

int pad_of(int width) { return std::max(4, width / 64); }

// The first row, from the top, where the pixel at column x is `c`; -1 if none.
int row_of(const RgbaImage& image, int x, Rgba8 c) {
  for (int y = 0; y < image.height; ++y) {
    if (image.at(x, y) == c) return y;
  }
  return -1;
}

}  // namespace

TEST_CASE("colour legend: a bar of the scale in the bottom-left corner", "[sheet]") {
  RgbaImage img(600, 400, kClear);
  draw_colour_legend(img, ColorScale::diverging, "-90 deg", "90 deg", "rotation");
  CHECK(img.at(599, 0).a == 0);    // untouched away from the corner
  bool red = false, blue = false;  // both ends of the diverging scale appear
  for (int y = 400 - colour_legend_height(600); y < 400; ++y)
    for (int x = 0; x < 300; ++x) {
      const Rgba8 c = img.at(x, y);
      red |= c.r > 240 && c.g < 80 && c.b < 80;
      blue |= c.b > 240 && c.r < 80 && c.g < 80;
    }
  CHECK(red);
  CHECK(blue);
}

TEST_CASE("colour legend: the bar runs from the low to the high end of the scale, a third wide",
          "[sheet]") {
  for (const int width : {64, 300, 1000, 2800}) {
    for (const ColorScale scale : {ColorScale::sequential, ColorScale::diverging}) {
      INFO("width " << width);
      RgbaImage img(width, 600, kClear);
      draw_colour_legend(img, scale, "0", "1", "title");
      const int pad = pad_of(width), bx = 2 * pad, bar_w = width / 3;
      const bool diverging = scale == ColorScale::diverging;
      const Rgba8 low = colormap(scale, diverging ? -1.0 : 0.0);
      const Rgba8 high = colormap(scale, 1.0);
      const int y = row_of(img, bx, low);
      REQUIRE(y >= 0);
      CHECK(img.at(bx + bar_w - 1, y) == high);
      CHECK(img.at(bx + bar_w, y) != high);  // the white box, past the bar's end
      CHECK(img.at(bx - 1, y) == Rgba8{255, 255, 255, 230});
      const Rgba8 middle = colormap(scale, diverging ? 0.0 : 0.5);
      const Rgba8 mid = img.at(bx + (bar_w - 1) / 2, y);
      CHECK(std::abs(mid.r - middle.r) + std::abs(mid.g - middle.g) + std::abs(mid.b - middle.b) <
            40);
      // The box's bottom-left corner sits `pad` pixels in from the picture's corner.
      CHECK(img.at(pad, img.height - pad - 1) == Rgba8{255, 255, 255, 230});
      CHECK(img.at(pad - 1, img.height - pad - 1) == kClear);
      CHECK(img.at(pad, img.height - pad) == kClear);
    }
  }
}

TEST_CASE("colour legend: everything drawn lies in its box, colour_legend_height() from the bottom",
          "[sheet]") {
  for (const int width : {64, 200, 640, 1920}) {
    RgbaImage img(width, 2000, kClear);
    draw_colour_legend(img, ColorScale::categorical, "0", "9", "E");
    const int top = img.height - colour_legend_height(width), pad = pad_of(width);
    int first = img.height, last = 0, last_x = 0, ink = 0;
    for (int y = 0; y < img.height; ++y)
      for (int x = 0; x < width; ++x) {
        const Rgba8 c = img.at(x, y);
        if (c == kClear) continue;
        first = std::min(first, y), last = std::max(last, y), last_x = std::max(last_x, x);
        ink += c.r < 128 && c.r == c.g && c.g == c.b;  // the grey ink of the text
      }
    INFO("width " << width);
    CHECK(first == top + pad);  // the box starts `pad` below the legend's top
    CHECK(last == img.height - pad - 1);
    CHECK(last_x == 3 * pad + width / 3 - 1);  // the box: the bar and a pad on each side
    CHECK(ink > 0);
  }
}

TEST_CASE("colour legend: pictures under 64 pixels are left as they are", "[sheet]") {
  for (const auto& [w, h] : {std::pair{63, 400}, std::pair{400, 63}, std::pair{1, 1}}) {
    RgbaImage img(w, h, {10, 20, 30, 40});
    const std::vector<std::uint8_t> before = img.pixels;
    draw_colour_legend(img, ColorScale::sequential, "lo", "hi", "t");
    CHECK(img.pixels == before);
  }
  RgbaImage empty;
  draw_colour_legend(empty, ColorScale::sequential, "lo", "hi", "t");
  CHECK(empty.pixels.empty());
}
