// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/interpolation/keyframe_spline.h"

#include <catch2/catch.hpp>

#include "core/errors.h"
#include "core/posture/random.h"

using Catch::Detail::Approx;
using morphkit::KeyframeSpline;

namespace {

Eigen::VectorXd at(const KeyframeSpline& s, double t) {
  Eigen::VectorXd v;
  s.evaluate(t, v);
  return v;
}

}  // namespace

TEST_CASE("KeyframeSpline: through every knot exactly, C1 at inner knots", "[interpolation]") {
  morphkit::Random r(7);
  for (const bool periodic : {false, true}) {
    for (int trial = 0; trial < 10; ++trial) {
      const int n = 3 + trial % 4;
      std::vector<double> knots{0.0};
      for (int j = 1; j < n; ++j) knots.push_back(knots.back() + r.uniform(0.05, 1.0));
      Eigen::MatrixXd values = Eigen::MatrixXd::Random(3, n);
      const KeyframeSpline s(knots, values, periodic);
      for (int j = 0; j < n; ++j) CHECK(at(s, knots[j]) == values.col(j));
      for (int j = 1; j + 1 < n; ++j) {
        const double h = 1e-9;
        const Eigen::VectorXd left = s.derivative(knots[j] - h), right = s.derivative(knots[j] + h);
        CHECK((left - right).norm() < 1e-5 * (1 + right.norm()));
      }
      if (periodic) {
        CHECK((s.derivative(knots.front()) - s.derivative(knots.back())).norm() <
              1e-9 * (1 + s.derivative(knots.front()).norm()));
      }
    }
  }
}

TEST_CASE("KeyframeSpline: straight lines stay straight, two knots are the segment",
          "[interpolation]") {
  const std::vector<double> knots{0.0, 0.2, 0.7, 1.0};
  Eigen::MatrixXd values(1, 4);
  for (int j = 0; j < 4; ++j) values(0, j) = 3.0 * knots[j] - 1.0;
  const KeyframeSpline line(knots, values, false);
  for (double t : {0.05, 0.3, 0.5, 0.9}) {
    CHECK(at(line, t)[0] == Approx(3.0 * t - 1.0).margin(1e-14));
    CHECK(line.derivative(t)[0] == Approx(3.0));
  }
  Eigen::MatrixXd two(1, 2);
  two << 1.0, 5.0;
  const KeyframeSpline segment({0.0, 1.0}, two, false);
  CHECK(at(segment, 0.25)[0] == Approx(2.0));
  CHECK(at(segment, -1.0)[0] == 1.0);  // clamped
  CHECK(at(segment, 2.0)[0] == 5.0);
}

TEST_CASE("KeyframeSpline: periodic with an offset repeats its velocity", "[interpolation]") {
  // An angle gaining one whole turn over the loop: the derivative at both ends agrees.
  Eigen::MatrixXd values(1, 4);
  values << 0.0, 2.0, 4.5, 6.283185307179586;
  const KeyframeSpline loop({0.0, 0.3, 0.6, 1.0}, values, true);
  CHECK(loop.derivative(0.0)[0] == Approx(loop.derivative(1.0)[0]));
  CHECK(loop.derivative(0.0)[0] > 0);
}

TEST_CASE("KeyframeSpline: refuses too few knots, times not increasing, counts that differ",
          "[interpolation]") {
  using morphkit::InvalidInput;
  CHECK_THROWS_AS(KeyframeSpline({0.0}, Eigen::MatrixXd::Zero(1, 1), false), InvalidInput);
  CHECK_THROWS_AS(KeyframeSpline({0.0, 1.0}, Eigen::MatrixXd::Zero(1, 2), true), InvalidInput);
  CHECK_THROWS_AS(KeyframeSpline({0.0, 0.5, 0.5}, Eigen::MatrixXd::Zero(1, 3), false),
                  InvalidInput);
  CHECK_THROWS_AS(KeyframeSpline({0.0, 0.5, 1.0}, Eigen::MatrixXd::Zero(1, 2), false),
                  InvalidInput);
  CHECK(KeyframeSpline::segment({0.0, 0.5, 1.0}, 0.5) == 1);
  CHECK(KeyframeSpline::segment({0.0, 0.5, 1.0}, 1.0) == 1);
  CHECK(KeyframeSpline::segment({0.0, 0.5, 1.0}, -1.0) == 0);
}
