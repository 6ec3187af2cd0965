// SPDX-License-Identifier: GPL-3.0-or-later
#include "formats/rotation_picture.h"

#include <catch2/catch.hpp>
#include <cmath>

#include "core/errors.h"
#include "formats/format_error.h"
#include "formats/format_test_support.h"
#include "formats/image_test_support.h"
#include "formats/random_morph.h"

using namespace morphkit;

namespace {

using Channels = std::vector<int>;
const Channels kWhite{255, 255, 255};
constexpr int kSize = 128;  // panel size: margin 8, the unit square drawn 112 pixels wide

// test::still_triangle(frames), frame k rotating the triangle by rotation(k) radians.
MorphFrames rotating_triangle(int frames, double (*rotation)(int)) {
  MorphFrames m = test::still_triangle(frames);
  for (int k = 0; k < frames; ++k)
    m.frames[k].rotations = Eigen::VectorXd::Constant(1, rotation(k));
  return m;
}

double minus_two_to_two(int k) { return (k - 2) * 0.1; }

DecodedImage drawn(const MorphFrames& m, int panels, bool y_down = false) {
  test::ScratchDir dir;
  RotationPictureOptions o;
  o.panels = panels, o.panel_size = kSize, o.y_down = y_down;
  write_rotation_picture(dir.path("r.png"), m, o);
  return test::read_png_file(dir.path("r.png"));
}

// Inside the triangle of panel p (y up): near its centroid.
Channels inside(const DecodedImage& image, int p) { return test::pixel(image, p * kSize + 45, 82); }

}  // namespace

TEST_CASE("write_rotation_picture: a PNG strip, bad options refused") {
  test::ScratchDir dir;
  const MorphFrames m = test::random_morph(6, true);
  write_rotation_picture(dir.path("r.png"), m);
  const DecodedImage image = test::read_png_file(dir.path("r.png"));
  CHECK((image.width == 4 * 320 && image.height == 320 + 32));  // 4 frames of 5 panels
  RotationPictureOptions o;
  o.panels = 1;
  CHECK_THROWS_AS(write_rotation_picture(dir.path("bad.png"), m, o), InvalidInput);
  MorphFrames empty = m;
  empty.frames.clear();
  CHECK_THROWS_AS(write_rotation_picture(dir.path("bad.png"), empty), InvalidInput);
  CHECK(dir.entries() == std::vector<std::string>{"r.png"});
}

TEST_CASE("write_rotation_picture: red counter-clockwise, blue clockwise, light grey for none") {
  const MorphFrames m = rotating_triangle(5, minus_two_to_two);
  const DecodedImage three = drawn(m, 3);  // frames 0, 2, 4
  REQUIRE((three.width == 3 * kSize && three.height == kSize + kSize / 10));
  CHECK(inside(three, 0) == Channels{38, 38, 255});    // -0.2, the largest |angle|: full blue
  CHECK(inside(three, 1) == Channels{210, 210, 210});  // 0: colormap()'s neutral grey
  CHECK(inside(three, 2) == Channels{255, 38, 38});    // +0.2: full red
  const DecodedImage five = drawn(m, 5);
  // +0.1: half strength, 210 + 45 / 2 and 210 - (210 - 38.25) / 2, rounded.
  CHECK(inside(five, 3) == Channels{233, 124, 124});
  CHECK(inside(five, 1) == Channels{124, 124, 233});
  // Outside the triangle the panel stays white.
  for (int p = 0; p < 5; ++p) CHECK(test::pixel(five, p * kSize + 110, 20) == kWhite);
  // The caption under each panel.
  CHECK(test::count_pixels(five, 0, kSize, 5 * kSize - 1, kSize + kSize / 10 - 1,
                           [](const Channels& c) { return c[0] < 128; }) > 0);
}

TEST_CASE("write_rotation_picture: more panels than frames shows each frame once") {
  const DecodedImage image = drawn(rotating_triangle(2, minus_two_to_two), 8);
  CHECK(image.width == 2 * kSize);
  CHECK(inside(image, 0) == Channels{38, 38, 255});  // -0.2 and -0.1: the first is the largest
  CHECK(inside(image, 1) == Channels{124, 124, 233});
}

TEST_CASE("write_rotation_picture: inverted triangles are black, frames without rotations grey") {
  MorphFrames m = rotating_triangle(2, minus_two_to_two);
  m.frames[1].vertices << 0, 0, 0, 1, 1, 0;  // the same triangle, clockwise
  const DecodedImage image = drawn(m, 2);
  CHECK(inside(image, 1) == Channels{0, 0, 0});
  const DecodedImage grey = drawn(test::still_triangle(3), 3);
  for (int p = 0; p < 3; ++p) CHECK(inside(grey, p) == Channels{228, 228, 228});
}

TEST_CASE("write_rotation_picture: y_down draws the shape upside down") {
  const MorphFrames m = rotating_triangle(2, minus_two_to_two);
  const DecodedImage up = drawn(m, 2), down = drawn(m, 2, true);
  // (30, 110) is inside the triangle drawn y up and outside it drawn y down; (30, 20) the reverse.
  CHECK(test::pixel(up, 30, 110) != kWhite);
  CHECK(test::pixel(up, 30, 20) == kWhite);
  CHECK(test::pixel(down, 30, 110) == kWhite);
  CHECK(test::pixel(down, 30, 20) != kWhite);
}

TEST_CASE("write_rotation_picture: bad options and mismatched frames are refused") {
  test::ScratchDir dir;
  const MorphFrames good = rotating_triangle(3, minus_two_to_two);
  for (const auto& [panels, size] :
       {std::pair{1, 320}, std::pair{33, 320}, std::pair{5, 63}, std::pair{5, 4097}}) {
    RotationPictureOptions o;
    o.panels = panels, o.panel_size = size;
    CHECK_THROWS_WITH(write_rotation_picture(dir.path("x.png"), good, o),
                      "write_rotation_picture: panels must be in 2..32, panel size in 64..4096");
  }
  RotationPictureOptions edge;
  edge.panels = 32, edge.panel_size = 64;
  CHECK_NOTHROW(write_rotation_picture(dir.path("edge.png"), good, edge));
  MorphFrames m = good;
  m.frames[1].vertices.conservativeResize(2, 2);
  CHECK_THROWS_WITH(write_rotation_picture(dir.path("x.png"), m),
                    "write_rotation_picture: frame sizes differ from the mesh");
  m = good;
  m.frames[2].rotations = Eigen::VectorXd::Zero(2);
  CHECK_THROWS_AS(write_rotation_picture(dir.path("x.png"), m), InvalidInput);
  m = good;
  m.frames[0].vertices(1, 0) = NAN;
  CHECK_THROWS_AS(write_rotation_picture(dir.path("x.png"), m), InvalidInput);
  CHECK(dir.entries() == std::vector<std::string>{"edge.png"});
  CHECK_THROWS_AS(write_rotation_picture(dir.path("none/r.png"), good), OutputError);
}
