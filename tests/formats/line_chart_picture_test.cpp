// SPDX-License-Identifier: GPL-3.0-or-later
#include "formats/line_chart_picture.h"

#include <catch2/catch.hpp>
#include <cmath>

#include "core/errors.h"
#include "formats/format_test_support.h"
#include "formats/image_test_support.h"

using namespace morphkit;

namespace {

using Channels = std::vector<int>;

// The palette's first three colours (blue, red, green) over white, at least half strength.
bool bluish(const Channels& c) { return c[2] - c[0] > 80; }
bool reddish(const Channels& c) { return c[0] - c[2] > 80 && c[0] - c[1] > 80; }
bool greenish(const Channels& c) { return c[1] - c[0] > 50 && c[1] - c[2] > 50; }

// The plot area of write_line_chart_picture() for a width x height picture.
struct Plot {
  int left, right, top, bottom, line;
  Plot(int width, int height)
      : left(width / 10),
        right(width - width / 5),
        top(height / 8 + static_cast<int>(30 * (width / 1100.0)) + 8),
        bottom(height - height / 6),
        line(static_cast<int>(30 * (width / 1100.0)) + 8) {}
};

}  // namespace

TEST_CASE("line chart picture: a PNG of the requested size, bad series refused",
          "[formats][posture]") {
  test::ScratchDir scratch;
  const std::string path = scratch.path("chart.png");
  LineChartOptions o;
  o.width = 500, o.height = 300, o.title = "error";
  write_line_chart_picture(path, {{"a", {1, 2, 3}}, {"truth", {2, 2, 2}, true}}, o);
  const DecodedImage image = test::read_png_file(path);
  CHECK((image.width == 500 && image.height == 300 && image.channels == 3));
  CHECK(test::pixel(image, 0, 0) == Channels{255, 255, 255});
  CHECK(test::pixel(image, 499, 299) == Channels{255, 255, 255});
  CHECK_THROWS_WITH(write_line_chart_picture(path, {}), "line chart: no series");
  CHECK_THROWS_WITH(write_line_chart_picture(path, {{"empty", {}}}),
                    "line chart: series 'empty' is empty");
  CHECK_THROWS_WITH(write_line_chart_picture(path, {{"nan", {1, NAN}}}),
                    "line chart: series 'nan' not finite");
  CHECK_THROWS_AS(write_line_chart_picture(path, {{"inf", {INFINITY}}}), InvalidInput);
  for (const auto& [w, h] :
       {std::pair{199, 300}, std::pair{8193, 300}, std::pair{500, 149}, std::pair{500, 8193}}) {
    o.width = w, o.height = h;
    CHECK_THROWS_WITH(
        write_line_chart_picture(path, {{"a", {1}}}, o),
        "line chart: size " + std::to_string(w) + "x" + std::to_string(h) + " out of range");
  }
  CHECK(scratch.entries() == std::vector<std::string>{"chart.png"});
  CHECK_THROWS_AS(write_line_chart_picture(scratch.path("none/c.png"), {{"a", {1}}}), OutputError);
}

TEST_CASE("line chart picture: the y range spans every value, the x range the longest series",
          "[formats][posture]") {
  test::ScratchDir scratch;
  LineChartOptions o;
  o.width = 500, o.height = 300;
  // A rising diagonal from the lowest to the highest value over the whole x range.
  write_line_chart_picture(scratch.path("c.png"), {{"rise", {-4, 1, 6}}, {"short", {0}}}, o);
  const DecodedImage image = test::read_png_file(scratch.path("c.png"));
  const Plot p(500, 300);
  int min_x = 500, max_x = 0, min_y = 300, max_y = 0;
  for (int y = 0; y < 300; ++y)
    for (int x = p.left + 1; x < p.right + 5; ++x) {
      if (!bluish(test::pixel(image, x, y))) continue;
      min_x = std::min(min_x, x), max_x = std::max(max_x, x);
      min_y = std::min(min_y, y), max_y = std::max(max_y, y);
    }
  CHECK(std::abs(min_x - p.left) <= 2);
  CHECK(std::abs(max_x - p.right) <= 2);
  CHECK(std::abs(min_y - p.top) <= 2);
  CHECK(std::abs(max_y - p.bottom) <= 2);
  // Series 1 (red) is one value, 0: a dot at x = 0 of the axis, 40% up the y range.
  const int dot_y = p.bottom - static_cast<int>(0.4 * (p.bottom - p.top));
  CHECK(test::count_pixels(image, p.left - 3, dot_y - 3, p.left + 3, dot_y + 3, reddish) > 0);
  // The legend: a swatch of each colour right of the plot.
  const int ly = p.top - p.line / 4;
  CHECK(test::count_pixels(image, p.right + 10, ly - 1, p.right + 30, ly + 1, bluish) > 10);
  CHECK(test::count_pixels(image, p.right + 10, ly + p.line - 1, p.right + 30, ly + p.line + 1,
                           reddish) > 10);
}

TEST_CASE("line chart picture: dashed series are dots, colours follow the palette index",
          "[formats][posture]") {
  test::ScratchDir scratch;
  LineChartOptions o;
  o.width = 500, o.height = 300;
  LineSeries truth{"truth", {2, 2, 2}, true, 2};  // green dots at 20% of the y range
  write_line_chart_picture(scratch.path("c.png"), {{"rise", {0, 10}}, truth}, o);
  const DecodedImage image = test::read_png_file(scratch.path("c.png"));
  const Plot p(500, 300);
  const int y = p.bottom - static_cast<int>(0.2 * (p.bottom - p.top));
  const int mid = (p.left + p.right) / 2;
  for (const int x : {p.left, mid, p.right}) {
    CHECK(test::count_pixels(image, x - 2, y - 2, x + 2, y + 2, greenish) > 0);
  }
  CHECK(test::count_pixels(image, p.left + 30, y - 2, mid - 20, y + 2, greenish) == 0);
  CHECK(test::count_pixels(image, mid + 20, y - 2, p.right - 20, y + 2, greenish) == 0);
  // Series 1 took palette colour 2: no red anywhere.
  CHECK(test::count_pixels(image, 0, 0, 500, 300, reddish) == 0);
}

TEST_CASE("line chart picture: a constant series lies on the bottom axis", "[formats][posture]") {
  test::ScratchDir scratch;
  LineChartOptions o;
  o.width = 500, o.height = 300;
  write_line_chart_picture(scratch.path("c.png"), {{"flat", {3, 3, 3, 3}}}, o);
  const DecodedImage image = test::read_png_file(scratch.path("c.png"));
  const Plot p(500, 300);
  CHECK(test::count_pixels(image, p.left + 5, p.bottom - 1, p.right - 5, p.bottom + 1, bluish) >
        p.right - p.left - 20);
  CHECK(test::count_pixels(image, p.left + 5, 0, p.right - 5, p.bottom - 3, bluish) == 0);
}
