// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/interpolation/keyframe_interpolator.h"

#include <catch2/catch.hpp>
#include <cmath>

#include "core/errors.h"
#include "core/geometry/count_inverted_triangles.h"
#include "core/triangulation/keyframe_triangulation.h"
#include "support/test_polygons.h"

using namespace morphkit;

namespace {

// K random star-shaped polygons of n vertices (seeded), one compatible mesh.
KeyframeMesh random_stars(int k, int n, std::uint64_t seed) {
  std::vector<Points2> shapes;
  for (int j = 0; j < k; ++j) shapes.push_back(test::random_star(n, seed * 10 + j));
  return keyframe_triangulation(shapes);
}

KeyframeOptions options(KeyframeInterpolation mode, bool loop = false) {
  KeyframeOptions o;
  o.interpolation = mode;
  o.loop = loop;
  return o;
}

constexpr KeyframeInterpolation kModes[] = {KeyframeInterpolation::smooth,
                                            KeyframeInterpolation::piecewise};

}  // namespace

TEST_CASE("KeyframeInterpolator: every keyframe exact, no inverted triangle, random K-meshes",
          "[interpolation][keyframe]") {
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    const int k = 3 + static_cast<int>(seed % 2);
    const KeyframeMesh mesh = random_stars(k, 10, seed);
    for (const KeyframeInterpolation mode : kModes) {
      for (const bool loop : {false, true}) {
        INFO("seed " << seed << (mode == KeyframeInterpolation::smooth ? " smooth" : " piecewise")
                     << (loop ? " loop" : ""));
        const KeyframeInterpolator interp(mesh, options(mode, loop));
        const std::vector<double>& T = interp.times();
        REQUIRE(T.size() == static_cast<std::size_t>(loop ? k + 1 : k));
        for (std::size_t j = 0; j < T.size(); ++j) {
          CHECK(interp.evaluate(T[j]) == mesh.shapes[interp.keyframe_shape(static_cast<int>(j))]);
        }
        for (int i = 0; i <= 40; ++i) {
          const Points2 V = interp.evaluate(i / 40.0);
          INFO("t " << i / 40.0);
          CHECK(count_inverted_triangles(V, mesh.triangles) == 0);
        }
      }
    }
  }
}

TEST_CASE("KeyframeInterpolator: rotation angles continuous through the keyframes",
          "[interpolation][keyframe]") {
  const KeyframeMesh mesh = random_stars(4, 12, 3);
  for (const KeyframeInterpolation mode : kModes) {
    const KeyframeInterpolator interp(mesh, options(mode, true));
    for (std::size_t j = 1; j + 1 < interp.times().size(); ++j) {
      const double t = interp.times()[j], h = 1e-7;
      const Eigen::VectorXd before = interp.rotations(t - h), after = interp.rotations(t + h);
      CHECK((after - before).cwiseAbs().maxCoeff() < 1e-4);
    }
    // No 2 pi jump anywhere: consecutive samples 1/200 apart move every angle by far less.
    Eigen::VectorXd last = interp.rotations(0.0);
    double worst = 0;
    for (int i = 1; i <= 200; ++i) {
      const Eigen::VectorXd r = interp.rotations(i / 200.0);
      worst = std::max(worst, (r - last).cwiseAbs().maxCoeff());
      last = r;
    }
    CHECK(worst < 0.5);
  }
}

TEST_CASE("KeyframeInterpolator: smooth mode has no kink in the angles, piecewise does",
          "[interpolation][keyframe]") {
  const KeyframeMesh mesh = random_stars(3, 12, 4);
  const auto kink = [&](KeyframeInterpolation mode) {
    const KeyframeInterpolator interp(mesh, options(mode));
    const double t = interp.times()[1], h = 1e-5;
    const Eigen::VectorXd r0 = interp.rotations(t - h), r1 = interp.rotations(t),
                          r2 = interp.rotations(t + h);
    return ((r2 - r1) / h - (r1 - r0) / h).cwiseAbs().maxCoeff();
  };
  CHECK(kink(KeyframeInterpolation::smooth) < 1e-3);
  CHECK(kink(KeyframeInterpolation::piecewise) > 1e-2);
}

TEST_CASE("KeyframeInterpolator: K = 2 is the pair's ArapInterpolator, bit for bit",
          "[interpolation][keyframe]") {
  const KeyframeMesh mesh = random_stars(2, 14, 5);
  const ArapInterpolator pair(mesh.pair(0, 1));
  for (const KeyframeInterpolation mode : kModes) {
    const KeyframeInterpolator interp(mesh, options(mode));
    for (int i = 0; i <= 10; ++i) {
      const double t = i / 10.0;
      CHECK(interp.evaluate(t) == pair.evaluate(t));
      CHECK(interp.rotations(t) == pair.rotations(t));
    }
  }
}

TEST_CASE("KeyframeInterpolator: keyframe times and turns are checked",
          "[interpolation][keyframe]") {
  const KeyframeMesh mesh = random_stars(3, 10, 6);
  KeyframeOptions o;
  o.times = {0.0, 0.7, 0.4};
  CHECK_THROWS_AS(KeyframeInterpolator(mesh, o), InvalidInput);
  o.times = {0.0, 1.0};
  CHECK_THROWS_WITH(KeyframeInterpolator(mesh, o), "2 keyframe times for 3 keyframes");
  o.times = {0.0, 0.5, 1.5};
  CHECK_THROWS_AS(KeyframeInterpolator(mesh, o), InvalidInput);
  o.times = {0.1, 0.3, 0.9};
  o.turns_deg = {0.0};
  CHECK_THROWS_WITH(KeyframeInterpolator(mesh, o), "1 turns for 2 segments");
  o.turns_deg = {360.0, 0.0};
  const KeyframeInterpolator turned(mesh, o);
  CHECK(turned.evaluate(0.0) == mesh.shapes[0]);  // before the first keyframe: held
  CHECK(turned.evaluate(0.3) == mesh.shapes[1]);
  CHECK(turned.evaluate(1.0) == mesh.shapes[2]);
  // The first segment turns one whole turn more than the shorter way.
  const KeyframeInterpolator plain(mesh, KeyframeOptions{});
  const double extra = turned.rotations(0.9)[0] - plain.rotations(1.0)[0];
  CHECK(std::abs(std::abs(extra) - 2 * 3.141592653589793) < 0.5);
  KeyframeMesh one = mesh;
  one.shapes.resize(1);
  CHECK_THROWS_AS(KeyframeInterpolator(one), InvalidInput);
}
