// SPDX-License-Identifier: GPL-3.0-or-later
#include "formats/histogram_picture.h"

#include <catch2/catch.hpp>
#include <cmath>

#include "core/errors.h"
#include "formats/format_test_support.h"
#include "formats/image_test_support.h"

using namespace morphkit;

namespace {

const std::vector<int> kWhite{255, 255, 255};
const std::vector<int> kBar{60, 140, 200};  // RGB of the bars

Distribution five_bins() {
  Distribution d;
  d.bin_width = 0.1;
  d.counts = {1, 5, 3, 0, 2};
  d.mean = 0.2;  // on bin borders, so that the marks cross no bar centre
  d.p90 = 0.4;
  d.max = 0.47;
  return d;
}

// The plot area of write_histogram_picture() for a width x height picture.
struct Plot {
  int left, right, top, bottom;
  explicit Plot(int width, int height)
      : left(width / 12), right(width - width / 24), top(height / 8), bottom(height - height / 6) {}
  int x_of_bin(int i, int bins) const { return left + i * (right - left) / bins; }
};

}  // namespace

TEST_CASE("histogram_picture: bars as high as their counts, scaled to the peak",
          "[formats][picture]") {
  test::ScratchDir dir;
  const Distribution d = five_bins();
  HistogramPictureOptions o;
  o.width = 640, o.height = 400;
  write_histogram_picture(dir.path("h.png"), d, o);
  const DecodedImage image = test::read_png_file(dir.path("h.png"));
  REQUIRE((image.width == 640 && image.height == 400 && image.channels == 3));
  const Plot p(640, 400);
  for (int i = 0; i < 5; ++i) {
    INFO("bin " << i);
    const int x = (p.x_of_bin(i, 5) + p.x_of_bin(i + 1, 5)) / 2;
    const int h = static_cast<int>(d.counts[i] / 5.0 * (p.bottom - p.top));
    if (h == 0) {
      CHECK(test::pixel(image, x, p.bottom - 2) == kWhite);
      continue;
    }
    CHECK(test::pixel(image, x, p.bottom - 2) == kBar);
    CHECK(test::pixel(image, x, p.bottom - h + 1) == kBar);
    CHECK(test::pixel(image, x, p.bottom - h - 2) == kWhite);
  }
  // Bars stop one pixel short of their bin's borders.
  CHECK(test::pixel(image, p.x_of_bin(1, 5) + 1, p.bottom - 10) == kBar);
  CHECK(test::pixel(image, p.x_of_bin(1, 5), p.bottom - 100) == kWhite);
  // The mean (red) and p90 (orange) marks.
  const int mid = (p.top + p.bottom) / 2;
  const int mean_x = p.left + static_cast<int>(0.2 / 0.5 * (p.right - p.left));
  const int p90_x = p.left + static_cast<int>(0.4 / 0.5 * (p.right - p.left));
  CHECK(test::count_pixels(image, mean_x - 2, mid, mean_x + 2, mid, [](const auto& c) {
          return c[0] > 180 && c[1] < 120 && c[2] < 120;
        }) > 0);
  CHECK(test::count_pixels(image, p90_x - 2, mid, p90_x + 2, mid, [](const auto& c) {
          return c[0] > 200 && c[1] > 130 && c[1] < 210 && c[2] < 110;
        }) > 0);
  CHECK(test::pixel(image, 0, 0) == kWhite);
  CHECK(test::pixel(image, 639, 399) == kWhite);
}

TEST_CASE("histogram_picture: the title goes above the plot, the options set the size",
          "[formats][picture]") {
  test::ScratchDir dir;
  const auto dark = [](const std::vector<int>& c) { return c[0] < 128; };
  for (const auto& [w, h] : {std::pair{200, 150}, std::pair{1100, 700}, std::pair{8192, 150}}) {
    HistogramPictureOptions o;
    o.width = w, o.height = h;
    write_histogram_picture(dir.path("plain.png"), five_bins(), o);
    o.title = "Edge deformation", o.x_label = "E";
    write_histogram_picture(dir.path("titled.png"), five_bins(), o);
    const DecodedImage plain = test::read_png_file(dir.path("plain.png"));
    const DecodedImage titled = test::read_png_file(dir.path("titled.png"));
    INFO(w << " x " << h);
    CHECK((plain.width == w && plain.height == h));
    CHECK((titled.width == w && titled.height == h));
    if (w > 8 * h) continue;  // wide and flat: the title lands above the picture
    // Above the plot, right of the percentage label: only the title.
    const Plot p(w, h);
    CHECK(test::count_pixels(plain, p.left + w / 7, 0, p.right, p.top - 1, dark) == 0);
    CHECK(test::count_pixels(titled, p.left + w / 7, 0, p.right, p.top - 1, dark) > 0);
  }
}

TEST_CASE("histogram_picture: an all-zero histogram draws no bar", "[formats][picture]") {
  test::ScratchDir dir;
  Distribution d = five_bins();
  d.counts = {0, 0, 0};
  write_histogram_picture(dir.path("z.png"), d);
  const DecodedImage image = test::read_png_file(dir.path("z.png"));
  CHECK(test::count_pixels(image, 0, 0, image.width, image.height,
                           [](const std::vector<int>& c) { return c == kBar; }) == 0);
  d.counts = {7};  // one bin: one bar over the whole axis
  write_histogram_picture(dir.path("one.png"), d);
  const Plot p(640, 400);
  CHECK(test::pixel(test::read_png_file(dir.path("one.png")), (p.left + p.right) / 3,
                    (p.top + p.bottom) / 2 - 30) == kBar);
}

TEST_CASE("histogram_picture: bad sizes and histograms are refused, nothing is written",
          "[formats][picture]") {
  test::ScratchDir dir;
  Distribution d = five_bins();
  for (const auto& [w, h] :
       {std::pair{199, 400}, std::pair{8193, 400}, std::pair{640, 149}, std::pair{640, 8193}}) {
    HistogramPictureOptions o;
    o.width = w, o.height = h;
    CHECK_THROWS_WITH(
        write_histogram_picture(dir.path("x.png"), d, o),
        "histogram picture: size " + std::to_string(w) + "x" + std::to_string(h) + " out of range");
  }
  d.counts.clear();
  CHECK_THROWS_WITH(write_histogram_picture(dir.path("x.png"), d),
                    "histogram picture: the histogram has no bins");
  d = five_bins();
  d.bin_width = 0;
  CHECK_THROWS_AS(write_histogram_picture(dir.path("x.png"), d), InvalidInput);
  d.bin_width = -0.1;
  CHECK_THROWS_AS(write_histogram_picture(dir.path("x.png"), d), InvalidInput);
  CHECK(dir.entries().empty());
  CHECK_THROWS_AS(write_histogram_picture(dir.path("no/such/folder/h.png"), five_bins()),
                  OutputError);
}
