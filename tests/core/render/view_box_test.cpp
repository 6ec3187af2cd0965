// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/render/view_box.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "core/errors.h"

using morphkit::fit_view_box;
using morphkit::InvalidInput;
using morphkit::Points2;
using morphkit::ViewBox;

namespace {

Points2 pts(std::initializer_list<double> xy) {
  std::vector<double> v(xy);
  Points2 P(static_cast<Eigen::Index>(v.size() / 2), 2);
  for (Eigen::Index i = 0; i < P.rows(); ++i) P.row(i) << v[2 * i], v[2 * i + 1];
  return P;
}

}  // namespace

TEST_CASE("fit_view_box: known boxes", "[render]") {
  const Points2 a = pts({0, 0, 2, 1});
  ViewBox b = fit_view_box({&a}, 200, 100, 0);  // already 2 : 1
  CHECK(b.x0 == 0);
  CHECK(b.y0 == 0);
  CHECK(b.x1 == 2);
  CHECK(b.y1 == 1);
  b = fit_view_box({&a}, 100, 100, 0);  // square: grown in y about the centre
  CHECK(b.x0 == 0);
  CHECK(b.x1 == 2);
  CHECK(b.y0 == -0.5);
  CHECK(b.y1 == 1.5);
  b = fit_view_box({&a}, 200, 100, 0.25);  // a quarter of the size on each side
  CHECK(b.x0 == -0.5);
  CHECK(b.x1 == 2.5);
  CHECK(b.y0 == -0.25);
  CHECK(b.y1 == 1.25);
  const Points2 c = pts({5, 7}), empty(0, 2);
  b = fit_view_box({&c, &empty, nullptr}, 30, 10, 0);  // one point: a box of height 1 around it
  CHECK(b.x1 - b.x0 == Approx(3));
  CHECK(b.y1 - b.y0 == Approx(1));
  CHECK((b.x0 + b.x1) / 2 == 5);
  CHECK((b.y0 + b.y1) / 2 == 7);
}

TEST_CASE("fit_view_box: the smallest box of the picture's aspect around every frame", "[render]") {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-50, 50);
  for (int trial = 0; trial < 100; ++trial) {
    const int w = 1 + static_cast<int>(rng() % 800), h = 1 + static_cast<int>(rng() % 800);
    std::vector<Points2> frames(1 + trial % 3, Points2(10, 2));
    std::vector<const Points2*> ptrs;
    double lo_x = INFINITY, lo_y = INFINITY, hi_x = -INFINITY, hi_y = -INFINITY;
    for (Points2& f : frames) {
      for (Eigen::Index i = 0; i < f.rows(); ++i) f.row(i) << u(rng), 0.3 * u(rng);
      lo_x = std::min(lo_x, f.col(0).minCoeff()), hi_x = std::max(hi_x, f.col(0).maxCoeff());
      lo_y = std::min(lo_y, f.col(1).minCoeff()), hi_y = std::max(hi_y, f.col(1).maxCoeff());
      ptrs.push_back(&f);
    }
    const double margin = (trial % 4) * 0.05;
    const ViewBox b = fit_view_box(ptrs, w, h, margin);
    INFO("trial " << trial << ": " << w << " by " << h << ", margin " << margin);
    const double bw = b.x1 - b.x0, bh = b.y1 - b.y0;
    CHECK(bw / bh == Approx(static_cast<double>(w) / h).epsilon(1e-12));
    CHECK((b.x0 + b.x1) / 2 == Approx((lo_x + hi_x) / 2).margin(1e-9));
    CHECK((b.y0 + b.y1) / 2 == Approx((lo_y + hi_y) / 2).margin(1e-9));
    // Every point inside with the margin, and tight along one axis.
    CHECK(b.x0 <= lo_x - margin * bw / (1 + 2 * margin) + 1e-9);
    CHECK(b.x1 >= hi_x + margin * bw / (1 + 2 * margin) - 1e-9);
    CHECK(b.y0 <= lo_y - margin * bh / (1 + 2 * margin) + 1e-9);
    CHECK(b.y1 >= hi_y + margin * bh / (1 + 2 * margin) - 1e-9);
    const bool tight_x = std::abs(bw / (1 + 2 * margin) - (hi_x - lo_x)) < 1e-9;
    const bool tight_y = std::abs(bh / (1 + 2 * margin) - (hi_y - lo_y)) < 1e-9;
    CHECK((tight_x || tight_y));
  }
}

TEST_CASE("fit_view_box: bad arguments throw InvalidInput", "[render]") {
  const Points2 a = pts({0, 0, 1, 1}), empty(0, 2);
  CHECK_THROWS_AS(fit_view_box({&a}, 0, 10, 0), InvalidInput);
  CHECK_THROWS_AS(fit_view_box({&a}, 10, -1, 0), InvalidInput);
  CHECK_THROWS_AS(fit_view_box({&a}, 10, 10, -0.1), InvalidInput);
  CHECK_THROWS_AS(fit_view_box({&a}, 10, 10, std::numeric_limits<double>::quiet_NaN()),
                  InvalidInput);
  CHECK_THROWS_AS(fit_view_box({}, 10, 10, 0), InvalidInput);
  CHECK_THROWS_AS(fit_view_box({&empty, nullptr}, 10, 10, 0), InvalidInput);
  Points2 nan = a;
  nan(1, 0) = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_AS(fit_view_box({&nan}, 10, 10, 0), InvalidInput);
}
