// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/triangulation/correspondence.h"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "core/errors.h"
#include "correspondence_checks.h"
#include "support/test_polygons.h"

namespace {

constexpr double kPi = 3.14159265358979323846;

using morphkit::automatic_correspondence;
using morphkit::Correspondence;
using morphkit::feature_correspondence;
using morphkit::FeatureCorrespondenceOptions;
using morphkit::InvalidInput;
using morphkit::Points2;
using morphkit::signed_area2;

// A unit circle (one vertex per degree) with thin spikes: each spike replaces the arc of +-2
// degrees around its angle by a tip at radius 1 + length. Counter-clockwise, starting at angle 0.
Points2 spiked_circle(const std::vector<std::pair<double, double>>& spikes) {
  std::vector<Eigen::RowVector2d> v;
  for (int d = 0; d < 360; ++d) {
    bool skip = false;
    for (const auto& [angle, length] : spikes) {
      const double off = std::remainder(d - angle, 360.0);
      if (std::abs(off) < 2.0) skip = true;
      if (std::abs(off) < 0.5) {
        const double a = angle * kPi / 180.0;
        v.emplace_back((1.0 + length) * std::cos(a), (1.0 + length) * std::sin(a));
      }
    }
    if (!skip) v.emplace_back(std::cos(d * kPi / 180.0), std::sin(d * kPi / 180.0));
  }
  Points2 P(static_cast<Eigen::Index>(v.size()), 2);
  for (std::size_t i = 0; i < v.size(); ++i) P.row(static_cast<Eigen::Index>(i)) = v[i];
  return P;
}

// The output point of c's target matched with the output source point nearest to p.
Eigen::RowVector2d matched(const Correspondence& c, const Eigen::RowVector2d& p) {
  Eigen::Index best = 0;
  double d = std::numeric_limits<double>::max();
  for (Eigen::Index i = 0; i < c.source.rows(); ++i) {
    const double e = (c.source.row(i) - p).norm();
    if (e < d) {
      d = e;
      best = i;
    }
  }
  return c.target.row(best);
}

}  // namespace

TEST_CASE("feature_correspondence: spike tips are matched with spike tips where arc length fails") {
  // The same three spikes, but their lengths are exchanged and one moves by 20 degrees: matching
  // by arc length shifts the correspondence along the long spikes, matching by shape does not.
  const Points2 P = spiked_circle({{30.0, 2.0}, {150.0, 0.5}, {260.0, 1.0}});
  const Points2 Q = spiked_circle({{30.0, 0.5}, {170.0, 2.0}, {260.0, 1.0}});
  auto tip = [](double angle, double length) {
    const double a = angle * kPi / 180.0;
    return Eigen::RowVector2d((1.0 + length) * std::cos(a), (1.0 + length) * std::sin(a));
  };
  const std::vector<std::pair<Eigen::RowVector2d, Eigen::RowVector2d>> tips = {
      {tip(30.0, 2.0), tip(30.0, 0.5)},
      {tip(150.0, 0.5), tip(170.0, 2.0)},
      {tip(260.0, 1.0), tip(260.0, 1.0)}};
  const Correspondence f = feature_correspondence(P, Q, 120);
  const Correspondence a = automatic_correspondence(P, Q, 120);
  CHECK(f.method == "features");
  double worst_features = 0.0;
  double worst_arclength = 0.0;
  for (const auto& [p, q] : tips) {
    worst_features = std::max(worst_features, (matched(f, p) - q).norm());
    worst_arclength = std::max(worst_arclength, (matched(a, p) - q).norm());
  }
  CAPTURE(worst_features, worst_arclength);
  CHECK(worst_features < 0.15);
  CHECK(worst_arclength > 0.5);  // the test shape really defeats arc length
}

TEST_CASE("feature_correspondence: a shape matched with a shifted, scaled copy of itself") {
  const Points2 P = morphkit::test::random_star(60, 5);
  Points2 Q(P.rows(), 2);
  for (Eigen::Index i = 0; i < P.rows(); ++i) {
    Q.row(i) = 3.0 * P.row((i + 17) % P.rows()) + Eigen::RowVector2d(10.0, -4.0);
  }
  const Correspondence c = feature_correspondence(P, Q, 90);
  REQUIRE(c.source.rows() == 90);
  double perimeter = 0.0;
  for (Eigen::Index i = 0; i < P.rows(); ++i)
    perimeter += (P.row((i + 1) % P.rows()) - P.row(i)).norm();
  double worst = 0.0;
  for (Eigen::Index i = 0; i < 90; ++i) {
    const Eigen::RowVector2d back = (c.target.row(i) - Eigen::RowVector2d(10.0, -4.0)) / 3.0;
    worst = std::max(worst, (back - c.source.row(i)).norm());
  }
  CAPTURE(worst, perimeter);
  // Within a few dense samples (the default is 720 per boundary here) of the identity.
  CHECK(worst < 4.0 * perimeter / 720.0);
}

TEST_CASE(
    "feature_correspondence: outputs are simple, on the boundaries, in the source orientation") {
  int matched = 0;
  for (std::uint64_t seed = 0; seed < 24; ++seed) {
    Points2 P = morphkit::test::random_polygon(30 + static_cast<int>(seed) * 7, seed);
    Points2 Q = morphkit::test::random_polygon(50 + static_cast<int>(seed) * 3, seed + 1);
    if (seed % 2 == 1) Q = Q.colwise().reverse().eval();
    INFO("seed " << seed);
    const int n = 100;
    Correspondence c;
    try {
      c = feature_correspondence(P, Q, n);
    } catch (const InvalidInput& e) {
      // Only a resampling too coarse for a thin feature may be refused, as in arc-length matching.
      CAPTURE(e.what());
      CHECK(std::string(e.what()).find("too few") != std::string::npos);
      continue;
    }
    ++matched;
    CHECK(c.target_reversed == (seed % 2 == 1));
    CHECK(signed_area2(P) > 0);  // the generators' orientation, which the outputs must keep
    morphkit::test::check_resampled_polygons(c, P, Q, n);
  }
  CHECK(matched >= 20);  // refusals are the exception
}

TEST_CASE("feature_correspondence: deterministic; bad arguments refused") {
  const Points2 P = morphkit::test::random_spiky(80, 11);
  const Points2 Q = morphkit::test::random_star(120, 12);
  const Correspondence a = feature_correspondence(P, Q, 64);
  const Correspondence b = feature_correspondence(P, Q, 64);
  CHECK(a.source == b.source);
  CHECK(a.target == b.target);
  CHECK(a.cost == b.cost);
  CHECK_THROWS_AS(feature_correspondence(P, Q, 2), InvalidInput);
  FeatureCorrespondenceOptions bad;
  bad.turning_weight = -1.0;
  CHECK_THROWS_AS(feature_correspondence(P, Q, 64, bad), InvalidInput);
}
