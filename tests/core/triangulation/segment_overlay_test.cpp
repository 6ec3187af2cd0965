// SPDX-License-Identifier: GPL-3.0-or-later
// segment_overlay(): crossings, touching ends, collinear overlaps and the traced faces.
#include "core/triangulation/segment_overlay.h"

#include <catch2/catch.hpp>

namespace {

using morphkit::segment_overlay;
using morphkit::SegmentOverlay;
using morphkit::Vec2;

double area2(const SegmentOverlay& o, const std::vector<int>& loop) {
  double a = 0.0;
  for (std::size_t i = 0; i < loop.size(); ++i) {
    const Vec2& p = o.points[loop[i]];
    const Vec2& q = o.points[loop[(i + 1) % loop.size()]];
    a += p.x() * q.y() - p.y() * q.x();
  }
  return a;
}

double total_area2(const SegmentOverlay& o) {
  double a = 0.0;
  for (const auto& f : o.faces) a += area2(o, f);
  return a;
}

}  // namespace

TEST_CASE("segment_overlay: a square with both diagonals has one crossing and 4 triangles",
          "[overlay]") {
  const std::vector<Vec2> p = {{0, 0}, {2, 0}, {2, 2}, {0, 2}};
  const SegmentOverlay o = segment_overlay(p, {{0, 1}, {1, 2}, {2, 3}, {0, 3}, {0, 2}, {1, 3}});
  REQUIRE(o.crossings == 1);
  REQUIRE(o.points.size() == 5);
  CHECK(o.points[4] == Vec2(1, 1));
  CHECK(o.unbounded_faces == 1);
  REQUIRE(o.faces.size() == 4);
  for (const auto& f : o.faces) {
    CHECK(f.size() == 3);
    CHECK(area2(o, f) == Approx(2.0));
  }
}

TEST_CASE("segment_overlay: an end on another segment and a collinear overlap split exactly",
          "[overlay]") {
  // Square 0..3; a point 4 on the middle of edge 0-1 joined to 2 and 3; segment 0-4 overlaps 0-1.
  const std::vector<Vec2> p = {{0, 0}, {2, 0}, {2, 2}, {0, 2}, {1, 0}};
  const SegmentOverlay o =
      segment_overlay(p, {{0, 1}, {1, 2}, {2, 3}, {0, 3}, {2, 4}, {3, 4}, {0, 4}});
  CHECK(o.crossings == 0);
  CHECK(o.unbounded_faces == 1);
  REQUIRE(o.faces.size() == 3);
  CHECK(total_area2(o) == Approx(8.0));
  // The outer boundary passes through 4, so every face touching edge 0-1 holds it.
  int with_4 = 0;
  for (const auto& f : o.faces) with_4 += std::count(f.begin(), f.end(), 4) > 0;
  CHECK(with_4 == 3);
}

TEST_CASE("segment_overlay: a fan of chords crossing one segment", "[overlay]") {
  // Horizontal segment 0-1 crossed by 3 vertical ones: 3 crossings, faces tile the bounding box.
  const std::vector<Vec2> p = {{0, 1}, {4, 1}, {1, 0}, {1, 2}, {2, 0}, {2, 2},
                               {3, 0}, {3, 2}, {0, 0}, {4, 0}, {4, 2}, {0, 2}};
  std::vector<std::array<int, 2>> s = {{0, 1}, {2, 3}, {4, 5}, {6, 7}};
  // The box: bottom 8-2-4-6-9, right 9-1-10, top 10-7-5-3-11, left 11-0-8.
  for (const auto& e : std::vector<std::array<int, 2>>{{8, 2},
                                                       {2, 4},
                                                       {4, 6},
                                                       {6, 9},
                                                       {9, 1},
                                                       {1, 10},
                                                       {10, 7},
                                                       {7, 5},
                                                       {5, 3},
                                                       {3, 11},
                                                       {11, 0},
                                                       {0, 8}}) {
    s.push_back(e);
  }
  const SegmentOverlay o = segment_overlay(p, s);
  CHECK(o.crossings == 3);
  CHECK(o.faces.size() == 8);
  CHECK(o.unbounded_faces == 1);
  CHECK(total_area2(o) == Approx(16.0));
}
