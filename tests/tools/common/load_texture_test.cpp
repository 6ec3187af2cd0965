// SPDX-License-Identifier: GPL-3.0-or-later
#include "tools/common/load_texture.h"

#include <catch2/catch.hpp>

#include "formats/format_error.h"

using morphkit::Points2;
using morphkit::tools::load_texture;
using morphkit::tools::Texture;

namespace {
const std::string kTexture = std::string(MORPHKIT_TESTDATA_DIR) + "/silhouettes/human_texture.png";
}

TEST_CASE("load_texture: the image, its frame and its scale onto the frame") {
  Points2 mesh(2, 2);
  mesh << 0, 0, 127, 127;
  CHECK_FALSE(load_texture("", "", mesh).image);
  const Texture own = load_texture(kTexture, "", mesh);  // 128 x 128
  REQUIRE(own.image);
  CHECK(own.frame_width == 128);
  CHECK(own.scale_x() == 1);
  const Texture scaled = load_texture(kTexture, "64x32", Points2::Zero(1, 2));
  CHECK(scaled.frame_width == 64);
  CHECK(scaled.frame_height == 32);
  CHECK(scaled.scale_x() == 2);
  CHECK(scaled.scale_y() == 4);
}

TEST_CASE("load_texture: an image that misses a vertex names the file and the vertex") {
  Points2 mesh(2, 2);
  mesh << 0, 0, 130, 5;
  try {
    load_texture(kTexture, "", mesh);
    FAIL("no FormatError");
  } catch (const morphkit::FormatError& e) {
    CHECK_THAT(e.what(), Catch::Contains("human_texture.png: 128x128 image does not cover the "
                                         "mesh: vertex 1 at (130, 5)"));
  }
}
