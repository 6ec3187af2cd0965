// SPDX-License-Identifier: GPL-3.0-or-later
#include "formats/read_polygon.h"

#include <catch2/catch.hpp>
#include <filesystem>

#include "formats/format_test_support.h"
#include "formats/image_test_support.h"
#include "formats/json_polygon.h"

using namespace morphkit;

namespace {

// A binary PGM of `width` x `height` black pixels with the rectangle x0..x1, y0..y1 at `level`.
std::string rectangle_pgm(int width, int height, int x0, int y0, int x1, int y1, int level = 255) {
  std::string pixels(static_cast<std::size_t>(width) * height, '\0');
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x)
      pixels[static_cast<std::size_t>(y) * width + x] = static_cast<char>(level);
  return "P5\n" + std::to_string(width) + " " + std::to_string(height) + "\n255\n" + pixels;
}

}  // namespace

TEST_CASE("read_polygon: dispatches on the extension, case-insensitively") {
  test::ScratchDir scratch;
  test::write_file(scratch.path("square.JSON"), R"({"polygon": [[0, 0], [1, 0], [1, 1], [0, 1]]})");
  const PolygonInput input = read_polygon(scratch.path("square.JSON"));
  CHECK(input.kind == "json");
  CHECK(input.polygon.rows() == 4);
  CHECK(input.image_width == 0);

  const std::string missing = scratch.path("missing.json");
  CHECK(test::format_error_message([&] { read_polygon(missing); }) ==
        missing + ": cannot open: no such file");
  test::write_file(scratch.path("shape.xyz"), "");
  CHECK_THAT(test::format_error_message([&] { read_polygon(scratch.path("shape.xyz")); }),
             Catch::Contains("unknown file type '.xyz'"));
  CHECK_THAT(test::format_error_message([&] { read_polygon(scratch.path("noext")); }),
             Catch::Contains("no file extension"));
  // A dot in a folder name is not an extension.
  std::filesystem::create_directories(scratch.path("v1.5"));
  CHECK_THAT(test::format_error_message([&] { read_polygon(scratch.path("v1.5/shape")); }),
             Catch::Contains("v1.5/shape: no file extension (expected .json or an image"));
  test::write_file(scratch.path("broken.json"), "{\"polygon\": [[0, 0], [1]]}");
  CHECK(test::format_error_message([&] { read_polygon(scratch.path("broken.json")); }) ==
        scratch.path("broken.json") + ": polygon[1]: expected 2 elements, got 1");
}

TEST_CASE("read_polygon: an image file is traced in its pixel frame, with the options") {
  test::ScratchDir scratch;
  test::write_file(scratch.path("shape.PGM"), rectangle_pgm(32, 24, 3, 4, 20, 15, 150));
  const PolygonInput input = read_polygon(scratch.path("shape.PGM"));
  CHECK(input.kind == "image");
  CHECK(input.image_width == 32);
  CHECK(input.image_height == 24);
  REQUIRE(input.polygon.rows() == 4);  // the pixel-centre corners of the rectangle
  CHECK(input.polygon.col(0).minCoeff() == 3);
  CHECK(input.polygon.col(0).maxCoeff() == 20);
  CHECK(input.polygon.col(1).minCoeff() == 4);
  CHECK(input.polygon.col(1).maxCoeff() == 15);
  CHECK(signed_area2(input.polygon) > 0);
  // The threshold reaches the tracer: above the rectangle's grey level there is no shape.
  SilhouetteOptions high;
  high.threshold = 200;
  CHECK_THAT(test::format_error_message([&] { read_polygon(scratch.path("shape.PGM"), high); }),
             Catch::Contains("no foreground pixel (grey level > 200)"));
  // Tolerance 0 keeps every boundary pixel centre.
  SilhouetteOptions exact;
  exact.simplify_tolerance = 0;
  CHECK(read_polygon(scratch.path("shape.PGM"), exact).polygon.rows() == 2 * 17 + 2 * 11);
}

TEST_CASE("read_polygon: a grey JPEG silhouette is traced like the others") {
  std::string grey;
  for (int y = 0; y < 32; ++y)
    for (int x = 0; x < 48; ++x)
      grey += static_cast<char>((x - 24) * (x - 24) + (y - 16) * (y - 16) < 100 ? 255 : 0);
  test::ScratchDir dir;
  test::write_file(dir.path("disc.jpg"), test::make_jpeg(48, 32, 1, grey));
  const PolygonInput disc = read_polygon(dir.path("disc.jpg"));
  CHECK(disc.kind == "image");
  CHECK(disc.image_width == 48);
  CHECK(disc.polygon.rows() >= 6);
  CHECK(disc.polygon.col(0).minCoeff() >= 12);
  CHECK(disc.polygon.col(0).maxCoeff() <= 36);
}

TEST_CASE("read_polygon: undecodable images are FormatErrors naming the file") {
  test::ScratchDir scratch;
  test::write_file(scratch.path("broken.png"), "not a png");
  CHECK(test::format_error_message([&] { read_polygon(scratch.path("broken.png")); }) ==
        scratch.path("broken.png") +
            ": cannot decode image (not a PNG, JPEG, GIF, BMP or PNM file)");
  test::write_file(scratch.path("empty.png"), "");
  CHECK_THAT(test::format_error_message([&] { read_polygon(scratch.path("empty.png")); }),
             Catch::Contains("empty.png: cannot decode image (empty file)"));
  const std::string png =
      test::make_png(3, 2, 8, PNG_COLOR_TYPE_GRAY, test::bytes({0, 1, 2, 3, 4, 5}));
  test::write_file(scratch.path("cut.png"), png.substr(0, 30));
  CHECK_THAT(test::format_error_message([&] { read_polygon(scratch.path("cut.png")); }),
             Catch::Contains(scratch.path("cut.png") + ": cannot decode image"));
}

TEST_CASE("read_polygon: files over the size limits are refused before they are read") {
  test::ScratchDir scratch;
  // Sparse files: their size is all that is looked at.
  const auto sized = [&](const std::string& name, std::uintmax_t size) {
    test::write_file(scratch.path(name), "");
    std::filesystem::resize_file(scratch.path(name), size);
    return scratch.path(name);
  };
  const std::string json = sized("big.json", kMaxPolygonJsonBytes + 1);
  CHECK_THAT(test::format_error_message([&] { read_polygon(json); }),
             Catch::StartsWith(json + ": file of ") && Catch::EndsWith("over the limit of 16 MiB"));
  const std::string png = sized("big.png", kMaxImageFileBytes + (std::uintmax_t{1} << 20));
  CHECK(test::format_error_message([&] { read_polygon(png); }) ==
        png + ": file of 257 MiB is over the limit of 256 MiB");
  CHECK_THAT(
      test::format_error_message([&] { read_polygon(sized("big.JPEG", kMaxImageFileBytes + 1)); }),
      Catch::EndsWith("over the limit of 256 MiB"));
  // At the limit a file is read (and then refused for what it holds).
  const std::string edge = sized("edge.json", kMaxPolygonJsonBytes);
  CHECK_THAT(test::format_error_message([&] { read_polygon(edge); }),
             !Catch::Contains("over the limit"));
}
