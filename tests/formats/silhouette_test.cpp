// SPDX-License-Identifier: GPL-3.0-or-later
#include "formats/silhouette.h"

#include <catch2/catch.hpp>
#include <filesystem>

#include "core/errors.h"
#include "core/geometry/validate_polygon.h"
#include "formats/format_test_support.h"
#include "formats/read_polygon.h"

using namespace morphkit;

namespace {

GreyImage blank(int width, int height) {
  return {width, height, std::vector<std::uint8_t>(static_cast<std::size_t>(width) * height, 0)};
}

void fill_rect(GreyImage& image, int x0, int y0, int x1, int y1, std::uint8_t level = 255) {
  for (int y = y0; y <= y1; ++y) {
    for (int x = x0; x <= x1; ++x)
      image.pixels[static_cast<std::size_t>(y) * image.width + x] = level;
  }
}

void fill_disk(GreyImage& image, double cx, double cy, double r) {
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      if ((x - cx) * (x - cx) + (y - cy) * (y - cy) <= r * r) {
        image.pixels[static_cast<std::size_t>(y) * image.width + x] = 255;
      }
    }
  }
}

Points2 trace(const GreyImage& image, double tolerance = 1.0) {
  SilhouetteOptions options;
  options.simplify_tolerance = tolerance;
  return trace_silhouette(image, options, "test.png");
}

double cross(const Points2& P, Eigen::Index a, Eigen::Index b, Eigen::Index c) {
  return (P(b, 0) - P(a, 0)) * (P(c, 1) - P(a, 1)) - (P(b, 1) - P(a, 1)) * (P(c, 0) - P(a, 0));
}

// Brute force: no two non-adjacent edges meet, no two adjacent edges overlap.
bool is_simple(const Points2& P) {
  const Eigen::Index n = P.rows();
  const auto within = [&](Eigen::Index a, Eigen::Index b, Eigen::Index p) {
    return std::min(P(a, 0), P(b, 0)) <= P(p, 0) && P(p, 0) <= std::max(P(a, 0), P(b, 0)) &&
           std::min(P(a, 1), P(b, 1)) <= P(p, 1) && P(p, 1) <= std::max(P(a, 1), P(b, 1));
  };
  for (Eigen::Index i = 0; i < n; ++i) {
    const Eigen::Index a = i, b = (i + 1) % n;
    if (cross(P, a, b, (i + 2) % n) == 0 && within(a, b, (i + 2) % n)) return false;
    for (Eigen::Index j = i + 2; j < n; ++j) {
      const Eigen::Index c = j, d = (j + 1) % n;
      if (d == a) continue;
      const double o1 = cross(P, a, b, c), o2 = cross(P, a, b, d);
      const double o3 = cross(P, c, d, a), o4 = cross(P, c, d, b);
      if ((o1 * o2 < 0 && o3 * o4 < 0) || (o1 == 0 && within(a, b, c)) ||
          (o2 == 0 && within(a, b, d)) || (o3 == 0 && within(c, d, a)) ||
          (o4 == 0 && within(c, d, b))) {
        return false;
      }
    }
  }
  return true;
}

// The invariants every traced polygon has: >= 3 vertices, positive signed area on the raw pixel
// coordinates, no repeated consecutive vertex, no zero-width spike, integer coordinates in the
// image, and simple.
void check_clean(const Points2& P, const GreyImage& image) {
  REQUIRE(P.rows() >= 3);
  CHECK(signed_area2(P) > 0);
  const Eigen::Index n = P.rows();
  for (Eigen::Index i = 0; i < n; ++i) {
    const auto prev = P.row((i + n - 1) % n), next = P.row((i + 1) % n);
    CHECK(P.row(i) != next);
    CHECK(prev != next);
    CHECK(P(i, 0) == std::round(P(i, 0)));
    CHECK((P(i, 0) >= 0 && P(i, 0) < image.width && P(i, 1) >= 0 && P(i, 1) < image.height));
  }
  CHECK(is_simple(P));
}

}  // namespace

TEST_CASE("trace_silhouette: a filled rectangle gives its four pixel-centre corners") {
  GreyImage image = blank(40, 30);
  fill_rect(image, 5, 7, 24, 19);
  const Points2 P = trace(image);
  check_clean(P, image);
  REQUIRE(P.rows() == 4);
  CHECK(P.col(0).minCoeff() == 5);
  CHECK(P.col(0).maxCoeff() == 24);
  CHECK(P.col(1).minCoeff() == 7);
  CHECK(P.col(1).maxCoeff() == 19);
  CHECK(signed_area2(P) == 2.0 * 19 * 12);
  CHECK(P.row(0) == Eigen::RowVector2d(5, 7));  // starts at the top-left vertex

  const Points2 all = trace(image, 0.0);  // tolerance 0 keeps every boundary pixel centre
  check_clean(all, image);
  CHECK(all.rows() == 2 * 19 + 2 * 12);
}

TEST_CASE("trace_silhouette: a disk matches its drawn bounding box within 1 pixel") {
  GreyImage image = blank(101, 81);
  fill_disk(image, 50, 40, 30);
  for (double tolerance : {0.0, 0.5, 1.0, 2.0}) {
    INFO("tolerance " << tolerance);
    const Points2 P = trace(image, tolerance);
    check_clean(P, image);
    CHECK(std::abs(P.col(0).minCoeff() - 20) <= 1);
    CHECK(std::abs(P.col(0).maxCoeff() - 80) <= 1);
    CHECK(std::abs(P.col(1).minCoeff() - 10) <= 1);
    CHECK(std::abs(P.col(1).maxCoeff() - 70) <= 1);
    CHECK(signed_area2(P) / 2 == Approx(M_PI * 30 * 30).epsilon(0.05));
  }
}

TEST_CASE("trace_silhouette: 1-pixel hairs and shapes on the image border stay clean") {
  GreyImage image = blank(30, 30);
  fill_rect(image, 0, 0, 12, 12);  // touches the top-left border
  fill_rect(image, 13, 6, 25, 6);  // a 1-pixel-wide hair to the right
  fill_rect(image, 4, 13, 4, 29);  // a hair down to the bottom border
  for (double tolerance : {0.0, 1.0, 3.0}) {
    INFO("tolerance " << tolerance);
    const Points2 P = trace(image, tolerance);
    check_clean(P, image);
    CHECK(P.col(0).minCoeff() == 0);
    CHECK(P.col(1).minCoeff() == 0);
  }
}

TEST_CASE("trace_silhouette: parts touching diagonally keep the larger loop, still simple") {
  GreyImage image = blank(40, 40);
  fill_rect(image, 2, 2, 20, 20);
  fill_rect(image, 21, 21, 30, 30);  // touches the big square at one pixel corner
  fill_rect(image, 25, 2, 25, 12);   // joined through a 1-pixel bridge from a diagonal pixel
  for (double tolerance : {0.0, 1.0}) {
    const Points2 P = trace(image, tolerance);
    check_clean(P, image);
    CHECK(P.col(0).maxCoeff() == 20);
    CHECK(P.col(1).maxCoeff() == 20);
  }
}

TEST_CASE("trace_silhouette: a chain of squares touching at corners keeps the largest square") {
  GreyImage image = blank(300, 300);
  int largest_at = 0;
  for (int k = 0, at = 0; at + 5 <= 300; ++k) {
    const int size = k == 50 ? 5 : 3;  // the contour visits every corner pixel twice
    if (k == 50) largest_at = at;
    fill_rect(image, at, at, at + size - 1, at + size - 1);
    at += size;
  }
  for (double tolerance : {0.0, 1.0}) {
    const Points2 P = trace(image, tolerance);
    check_clean(P, image);
    CHECK(P.col(0).minCoeff() == largest_at);
    CHECK(P.col(0).maxCoeff() == largest_at + 4);
    CHECK(P.col(1).minCoeff() == largest_at);
  }
}

TEST_CASE("trace_silhouette: an 8-connected checkerboard traces its simple zigzag outline") {
  GreyImage image = blank(300, 200);
  for (int y = 0; y < 200; ++y) {
    for (int x = y % 2; x < 300; x += 2) image.pixels[y * 300 + x] = 255;
  }
  const Points2 P = trace(image, 0.0);
  check_clean(P, image);
  CHECK(P.col(0).maxCoeff() - P.col(0).minCoeff() >= 298);
  CHECK(P.col(1).maxCoeff() - P.col(1).minCoeff() >= 198);
}

TEST_CASE("trace_silhouette: a coarse tolerance never cuts across a narrow gap") {
  GreyImage image = blank(60, 60);
  fill_rect(image, 5, 5, 54, 54);
  fill_rect(image, 29, 5, 29, 50, 0);  // a slit one pixel wide: a U with touching arms
  fill_rect(image, 14, 20, 44, 20, 0);
  for (double tolerance : {1.0, 3.0, 10.0, 30.0}) {
    INFO("tolerance " << tolerance);
    check_clean(trace(image, tolerance), image);
  }
}

TEST_CASE("trace_silhouette: the largest shape wins and the threshold is respected") {
  GreyImage image = blank(60, 40);
  fill_rect(image, 2, 2, 10, 10);
  fill_rect(image, 20, 5, 50, 30, 100);  // largest, but grey 100
  SilhouetteOptions options;
  Points2 P = trace_silhouette(image, options, "x");
  CHECK(P.col(0).maxCoeff() == 10);
  options.threshold = 99;
  P = trace_silhouette(image, options, "x");
  CHECK(P.col(0).maxCoeff() == 50);
}

TEST_CASE("trace_silhouette: unusable images give FormatError naming the file") {
  CHECK(test::format_error_message([] { trace(GreyImage{}); }) == "test.png: empty image");
  CHECK_THAT(test::format_error_message([] { trace(blank(8, 8)); }),
             Catch::StartsWith("test.png: no foreground pixel (grey level > 127)"));
  GreyImage dot = blank(8, 8);
  fill_rect(dot, 3, 3, 3, 3);
  CHECK_THAT(test::format_error_message([&] { trace(dot); }), Catch::Contains("too thin"));
  GreyImage line = blank(8, 8);
  fill_rect(line, 1, 3, 6, 3);
  CHECK_THAT(test::format_error_message([&] { trace(line, 0.0); }), Catch::Contains("too thin"));
  SilhouetteOptions bad;
  bad.simplify_tolerance = -1;
  CHECK_THROWS_AS(trace_silhouette(line, bad, "x"), InvalidInput);
}

TEST_CASE("read_polygon: every kimia99 silhouette gives a clean polygon") {
  const std::filesystem::path dir =
      std::filesystem::path(MORPHKIT_SHARED_DATA_DIR) / "shapes/kimia99";
  if (!std::filesystem::is_directory(dir)) {
    WARN("skipped: " << dir.string() << " is absent");
    return;
  }
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".png") continue;
    INFO(entry.path().string());
    const PolygonInput input = read_polygon(entry.path().string());
    GreyImage frame{input.image_width, input.image_height, {}};
    check_clean(input.polygon, frame);
    CHECK_NOTHROW(validate_polygon(input.polygon, entry.path().string()));
    ++count;
  }
  CHECK(count == 99);
}

TEST_CASE("trace_silhouette: a frame keeps its hole, clockwise, pixel centres around it") {
  GreyImage image = blank(40, 30);
  fill_rect(image, 5, 5, 34, 24);
  fill_rect(image, 12, 10, 25, 19, 0);  // the hole
  std::vector<Points2> holes;
  std::vector<std::string> notes;
  const Points2 P = trace_silhouette(image, {}, "frame.png", &holes, &notes);
  check_clean(P, image);
  CHECK(notes.empty());
  REQUIRE(holes.size() == 1);
  const Points2& H = holes[0];
  CHECK(signed_area2(H) < 0);
  CHECK(H.rows() == 4);  // the hole's rim: pixels 11..26 by 9..20
  CHECK(H.col(0).minCoeff() == 11);
  CHECK(H.col(0).maxCoeff() == 26);
  CHECK(H.col(1).minCoeff() == 9);
  CHECK(H.col(1).maxCoeff() == 20);
  for (Eigen::Index i = 1; i < H.rows(); ++i) {  // starts at the top-most, then left-most vertex
    CHECK((H(0, 1) < H(i, 1) || (H(0, 1) == H(i, 1) && H(0, 0) < H(i, 0))));
  }
  CHECK(trace_silhouette(image, {}, "frame.png") == P);  // without `holes`: the filled shape
}

TEST_CASE("trace_silhouette: small holes and extra parts are ignored and named, never silently") {
  GreyImage image = blank(60, 40);
  fill_rect(image, 5, 5, 34, 34);
  fill_rect(image, 10, 10, 10, 10, 0);  // a 1-pixel hole: its 4 neighbours enclose 2 px^2 < 8
  fill_rect(image, 20, 20, 27, 27, 0);  // a hole kept
  fill_rect(image, 45, 5, 54, 14);      // a second part, 10 x 10 pixels
  fill_rect(image, 50, 30, 50, 30);     // a 1-pixel part
  std::vector<Points2> holes;
  std::vector<std::string> notes;
  trace_silhouette(image, {}, "x.png", &holes, &notes);
  CHECK(holes.size() == 1);
  REQUIRE(notes.size() == 3);
  std::sort(notes.begin(), notes.end());
  CHECK(notes[0] == "ignored a hole of 2.0 px^2 at (10, 9) (below the minimum area of 8.0 px^2)");
  CHECK(notes[1] == "ignored a part of 0.0 px^2 at (50, 30) (below the minimum area of 8.0 px^2)");
  CHECK(notes[2] ==
        "ignored a part of 81.0 px^2 at (45, 5) (only the largest part is kept: several "
        "parts are not supported yet)");
  SilhouetteOptions keep_all;
  keep_all.min_area = 0.0;
  holes.clear();
  notes.clear();
  trace_silhouette(image, keep_all, "x.png", &holes, &notes);
  CHECK(holes.size() == 2);
  CHECK(notes.size() == 2);  // the parts
}

TEST_CASE("trace_silhouette: with more_parts every part above the minimum area is kept") {
  GreyImage image = blank(60, 40);
  fill_rect(image, 5, 5, 34, 34);
  fill_rect(image, 20, 20, 27, 27, 0);  // a hole of part 0
  fill_rect(image, 45, 5, 54, 14);      // a second part, 10 x 10 pixels
  fill_rect(image, 47, 7, 51, 11, 0);   // its hole
  fill_rect(image, 50, 30, 50, 30);     // a 1-pixel part, below the minimum area
  fill_rect(image, 23, 23, 24, 24);     // an island inside part 0's hole, 2 x 2: 1 px^2, noted
  std::vector<Points2> holes;
  std::vector<std::string> notes;
  std::vector<PolygonWithHoles> more;
  const Points2 P = trace_silhouette(image, {}, "x.png", &holes, &notes, &more);
  CHECK(P == trace_silhouette(image, {}, "x.png", &holes, nullptr));  // part 0 as before
  REQUIRE(more.size() == 1);
  CHECK(more[0].outer.col(0).minCoeff() == 45);
  CHECK(signed_area2(more[0].outer) > 0);
  REQUIRE(more[0].holes.size() == 1);
  CHECK(signed_area2(more[0].holes[0]) < 0);
  REQUIRE(notes.size() == 2);
  std::sort(notes.begin(), notes.end());
  CHECK(notes[0] == "ignored a part of 0.0 px^2 at (50, 30) (below the minimum area of 8.0 px^2)");
  CHECK(notes[1] == "ignored a part of 1.0 px^2 at (23, 23) (below the minimum area of 8.0 px^2)");
  SilhouetteOptions keep_all;
  keep_all.min_area = 0.0;
  more.clear();
  holes.clear();
  trace_silhouette(image, keep_all, "x.png", &holes, &notes, &more);
  CHECK(more.size() == 2);  // the island joins; the 1-pixel part traces to 1 point (noted)
}
