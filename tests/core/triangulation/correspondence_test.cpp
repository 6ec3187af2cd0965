// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/triangulation/correspondence.h"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "core/errors.h"
#include "core/triangulation/check_helpers.h"
#include "correspondence_checks.h"
#include "support/test_polygons.h"

namespace {

constexpr double kPi = 3.14159265358979323846;

using morphkit::AnchorPair;
using morphkit::automatic_correspondence;
using morphkit::Correspondence;
using morphkit::InvalidInput;
using morphkit::Points2;
using morphkit::resample_with_anchors;
using morphkit::signed_area2;
using morphkit::test::check_resampled_polygons;
using morphkit::test::reversed;
using morphkit::test::rotate_start;

// Rectilinear polygon through integer corners, with a vertex at every unit step: resampling it to
// its perimeter's count reproduces its vertices exactly.
Points2 unit_step_polygon(const std::vector<std::pair<int, int>>& corners) {
  std::vector<double> xy;
  for (std::size_t i = 0; i < corners.size(); ++i) {
    const auto [x0, y0] = corners[i];
    const auto [x1, y1] = corners[(i + 1) % corners.size()];
    const int steps = std::abs(x1 - x0) + std::abs(y1 - y0);
    for (int s = 0; s < steps; ++s) {
      xy.push_back(x0 + (x1 - x0) / steps * s);
      xy.push_back(y0 + (y1 - y0) / steps * s);
    }
  }
  return morphkit::test::polygon(xy);
}

// An asymmetric polyomino outline, perimeter 26.
Points2 polyomino() {
  return unit_step_polygon({{0, 0}, {7, 0}, {7, 2}, {4, 2}, {4, 6}, {2, 6}, {2, 3}, {0, 3}});
}

double perimeter_between(const Points2& P, int a, int b) {
  const int m = static_cast<int>(P.rows());
  const int edges = a == b ? m : ((b - a) % m + m) % m;
  double l = 0.0;
  for (int k = 0; k < edges; ++k) l += (P.row((a + k + 1) % m) - P.row((a + k) % m)).norm();
  return l;
}

int find_row(const Points2& R, const Eigen::RowVector2d& p) {
  for (Eigen::Index r = 0; r < R.rows(); ++r) {
    if (R(r, 0) == p(0) && R(r, 1) == p(1)) return static_cast<int>(r);
  }
  return -1;
}

std::string message(const std::function<void()>& f) {
  try {
    f();
  } catch (const InvalidInput& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("resample_with_anchors: anchors are kept exactly, in order, spans by arc length") {
  const Points2 P = morphkit::test::random_star(40, 3);
  const Points2 Q = morphkit::test::random_spiky(57, 4);
  const std::vector<AnchorPair> anchors = {{0, 0}, {10, 20}, {25, 31}, {33, 50}};
  const int n = 80;
  const Correspondence c = resample_with_anchors(P, Q, anchors, n);
  CHECK(c.method == "anchors");
  CHECK_FALSE(c.target_reversed);
  check_resampled_polygons(c, P, Q, n);
  std::vector<int> rows;
  for (const AnchorPair& a : anchors) {
    const int r = find_row(c.source, P.row(a.source));
    REQUIRE(r >= 0);
    CHECK(c.target(r, 0) == Q(a.target, 0));
    CHECK(c.target(r, 1) == Q(a.target, 1));
    rows.push_back(r);
  }
  CHECK(rows[0] == 0);
  CHECK(std::is_sorted(rows.begin(), rows.end()));
  rows.push_back(n);
  const double lp = perimeter_between(P, 0, 0);
  const double lq = perimeter_between(Q, 0, 0);
  for (std::size_t k = 0; k < anchors.size(); ++k) {
    const AnchorPair& a = anchors[k];
    const AnchorPair& b = anchors[(k + 1) % anchors.size()];
    const double w = 0.5 * (perimeter_between(P, a.source, b.source) / lp +
                            perimeter_between(Q, a.target, b.target) / lq);
    CHECK(std::abs((rows[k + 1] - rows[k]) - n * w) <= 1.0);
  }
}

TEST_CASE("resample_with_anchors: the first anchor becomes row 0, cyclic wrap allowed") {
  const Points2 P = morphkit::test::random_star(40, 5);
  const Points2 Q = morphkit::test::random_star(30, 6);
  const Correspondence c = resample_with_anchors(P, Q, {{30, 25}, {5, 2}, {12, 9}}, 50);
  check_resampled_polygons(c, P, Q, 50);
  CHECK(c.source.row(0) == P.row(30));
  CHECK(c.target.row(0) == Q.row(25));
  const Correspondence one = resample_with_anchors(P, Q, {{7, 11}}, 64);
  check_resampled_polygons(one, P, Q, 64);
  CHECK(one.source.row(0) == P.row(7));
  CHECK(one.target.row(0) == Q.row(11));
}

TEST_CASE("resample_with_anchors: out-of-range anchors name the anchor and the index") {
  const Points2 P = morphkit::test::random_star(40, 3);
  const Points2 Q = morphkit::test::random_spiky(57, 4);
  CHECK(message([&] {
          resample_with_anchors(P, Q, {{0, 0}, {40, 3}}, 60);
        }) == "anchor 1: source index 40 out of range [0, 40)");
  CHECK(message([&] {
          resample_with_anchors(P, Q, {{0, -1}}, 60);
        }) == "anchor 0: target index -1 out of range [0, 57)");
}

TEST_CASE("resample_with_anchors: anchors out of cyclic order throw") {
  const Points2 P = morphkit::test::random_star(40, 3);
  const Points2 Q = morphkit::test::random_spiky(57, 4);
  CHECK(message([&] {
          resample_with_anchors(P, Q, {{0, 0}, {20, 10}, {10, 20}}, 60);
        }) ==
        "anchors 1 and 2 (source vertices 20 and 10) are not in strictly increasing cyclic "
        "order along the source");
  CHECK(message([&] {
          resample_with_anchors(P, Q, {{0, 0}, {10, 20}, {20, 10}}, 60);
        }) ==
        "anchors 1 and 2 (target vertices 20 and 10) are not in strictly increasing cyclic "
        "order along the target");
  // The same vertex twice, and a list that goes round more than once.
  CHECK_THROWS_AS(resample_with_anchors(P, Q, {{0, 0}, {0, 5}}, 60), InvalidInput);
  CHECK_THROWS_AS(resample_with_anchors(P, Q, {{10, 10}, {30, 30}, {5, 40}, {20, 50}}, 60),
                  InvalidInput);
}

TEST_CASE("resample_with_anchors: too few points or no anchors throw") {
  const Points2 P = morphkit::test::random_star(40, 3);
  const Points2 Q = morphkit::test::random_spiky(57, 4);
  CHECK_THROWS_AS(resample_with_anchors(P, Q, {{0, 0}}, 2), InvalidInput);
  CHECK_THROWS_AS(resample_with_anchors(P, Q, {{0, 0}, {5, 5}, {10, 10}, {15, 15}}, 3),
                  InvalidInput);
  Points2 regular(20, 2);
  for (int i = 0; i < 20; ++i) regular.row(i) << std::cos(0.1 * kPi * i), std::sin(0.1 * kPi * i);
  CHECK_NOTHROW(resample_with_anchors(regular, regular, {{0, 0}, {5, 5}, {10, 10}, {15, 15}}, 4));
  CHECK_THROWS_AS(resample_with_anchors(P, Q, {}, 30), InvalidInput);
  const Points2 bow = morphkit::test::polygon({0, 0, 1, 1, 1, 0, 0, 1});
  CHECK(message([&] { resample_with_anchors(bow, Q, {{0, 0}}, 30); }).rfind("source: ", 0) == 0);
}

TEST_CASE("resample_with_anchors: a target of opposite orientation is reversed to match") {
  const Points2 P = morphkit::test::random_star(40, 3);
  const Points2 Q = morphkit::test::random_spiky(57, 4);
  const std::vector<AnchorPair> anchors = {{0, 0}, {10, 20}, {25, 31}};
  const Correspondence forward = resample_with_anchors(P, Q, anchors, 70);
  // The same anchors expressed in the reversed target's indices.
  const Points2 Qr = reversed(Q);
  std::vector<AnchorPair> rev;
  for (const AnchorPair& a : anchors) rev.push_back({a.source, (57 - a.target) % 57});
  const Correspondence c = resample_with_anchors(P, Qr, rev, 70);
  CHECK(c.target_reversed);
  CHECK(c.source == forward.source);
  CHECK(c.target == forward.target);
  CHECK(signed_area2(c.target) > 0);
}

TEST_CASE("automatic_correspondence: recovers a known cyclic shift") {
  const Points2 P = polyomino();
  REQUIRE(P.rows() == 26);
  const Points2 Q = rotate_start(P, 9);  // Q's row i is P's row i + 9
  const Correspondence c = automatic_correspondence(P, Q, 26);
  CHECK(c.method == "automatic");
  CHECK_FALSE(c.target_reversed);
  CHECK(c.target_shift == 17);
  CHECK(c.cost == 0.0);
  CHECK(c.source == P);
  CHECK(c.target == P);

  // Scale and translation are normalised away.
  const Points2 Qt = morphkit::test::transformed(Q, 0.0, 3.0, 10.0, -5.0);
  const Correspondence t = automatic_correspondence(P, Qt, 26);
  CHECK(t.target_shift == 17);
  CHECK(t.cost == Approx(0.0).margin(1e-20));
  CHECK(t.target == morphkit::test::transformed(P, 0.0, 3.0, 10.0, -5.0));
}

TEST_CASE("automatic_correspondence: a reversed target is reversed back, never mirrored") {
  const Points2 P = polyomino();
  const Points2 Q = reversed(rotate_start(P, 9));  // clockwise
  REQUIRE(signed_area2(Q) < 0);
  const Correspondence c = automatic_correspondence(P, Q, 26);
  CHECK(c.target_reversed);
  CHECK(c.target_shift == 17);
  CHECK(c.cost == 0.0);
  CHECK(c.target == P);
  // Same orientation in: never reversed, even when the mirror image would fit better.
  Points2 mirrored = P;
  mirrored.col(0) *= -1.0;
  const Correspondence m = automatic_correspondence(P, reversed(mirrored), 26);
  CHECK_FALSE(m.target_reversed);
  CHECK(signed_area2(m.target) > 0);
}

TEST_CASE("automatic_correspondence: outputs keep the source orientation and stay simple") {
  for (std::uint64_t seed = 0; seed < 30; ++seed) {
    Points2 P = morphkit::test::random_polygon(30 + static_cast<int>(seed) * 7, seed);
    const Points2 Q = morphkit::test::random_polygon(50 + static_cast<int>(seed) * 3, seed + 1);
    if (seed % 2 == 1) P = reversed(P);
    const int n = 200;
    INFO("seed " << seed);
    const Correspondence c = automatic_correspondence(P, Q, n);
    CHECK(c.target_reversed == (seed % 2 == 1));
    check_resampled_polygons(c, P, Q, n);
    CHECK(c.source.row(0) == P.row(0));
  }
}

TEST_CASE("automatic_correspondence: deterministic") {
  const Points2 P = morphkit::test::random_spiky(80, 11);
  const Points2 Q = morphkit::test::random_star(120, 12);
  const Correspondence a = automatic_correspondence(P, Q, 150);
  const Correspondence b = automatic_correspondence(P, Q, 150);
  CHECK(a.source == b.source);
  CHECK(a.target == b.target);
  CHECK(a.target_shift == b.target_shift);
  CHECK(a.cost == b.cost);
  CHECK_THROWS_AS(automatic_correspondence(P, Q, 2), InvalidInput);
}

TEST_CASE("automatic_correspondence: too few points for a thin shape are reported") {
  // A comb with thin teeth resampled to 8 points cuts across the gaps.
  const Points2 comb = morphkit::test::polygon(
      {0, 0, 5, 0, 5, 1, 4.9, 1, 4.9, 6, 4.7, 6, 4.7, 1, 0.3, 1, 0.3, 6, 0.1, 6, 0.1, 1, 0, 1});
  const Points2 Q = morphkit::test::random_star(12, 1);
  const std::string m = message([&] { automatic_correspondence(comb, Q, 8); });
  CAPTURE(m);
  CHECK(m.find("too few") != std::string::npos);
}
