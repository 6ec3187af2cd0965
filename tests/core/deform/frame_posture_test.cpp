// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/deform/frame_posture.h"

#include <catch2/catch.hpp>
#include <limits>

#include "core/errors.h"
#include "core/posture/procedural_motion.h"

using Catch::Detail::Approx;
using namespace morphkit;

TEST_CASE("frame posture: the padded joints fill the picture, centred", "[deform]") {
  const Skeleton s = procedural_motion(ProceduralMotionOptions{"calibrate", 0.1})[0];
  for (const auto& [w, h] : {std::pair{256, 256}, std::pair{640, 200}, std::pair{100, 400}}) {
    const double pad = 0.15, fill = 0.9;
    const JointCamera camera = frame_posture(s, w, h, pad, fill);
    CHECK(camera.model == CameraModel::orthographic);
    const Joints2 p = camera.project(s);
    const Eigen::RowVector2d lo = p.colwise().minCoeff().array() - pad * camera.scale;
    const Eigen::RowVector2d hi = p.colwise().maxCoeff().array() + pad * camera.scale;
    // Centred on the picture's centre pixel, and the tighter direction is exactly `fill` full.
    CHECK(0.5 * (lo.x() + hi.x()) == Approx(0.5 * (w - 1)));
    CHECK(0.5 * (lo.y() + hi.y()) == Approx(0.5 * (h - 1)));
    const double used = std::max((hi.x() - lo.x()) / w, (hi.y() - lo.y()) / h);
    CHECK(used == Approx(fill));
    CHECK(lo.x() > 0);
    CHECK(lo.y() > 0);
    CHECK(hi.x() < w);
    CHECK(hi.y() < h);
    // y up in metres becomes y down in pixels: the head is above the feet.
    CHECK(p(joint_index("Head"), 1) < p(joint_index("FootLeft"), 1));
  }
}

TEST_CASE("frame posture: capsule figure radii scale with the camera", "[deform]") {
  JointCamera camera;
  camera.scale = 200;
  const CapsuleFigure figure = capsule_figure(camera);
  CHECK(figure.limb_radius == Approx(10));
  CHECK(figure.head_radius == Approx(22));
  CHECK(figure.torso_half_width == 0);
}

TEST_CASE("frame posture: bad sizes, options and postures throw", "[deform]") {
  const Skeleton s = procedural_motion(ProceduralMotionOptions{"calibrate", 0.1})[0];
  CHECK_THROWS_AS(frame_posture(s, 0, 10), InvalidInput);
  CHECK_THROWS_AS(frame_posture(s, 10, -1), InvalidInput);
  CHECK_THROWS_AS(frame_posture(s, 10, 10, -0.1), InvalidInput);
  CHECK_THROWS_AS(frame_posture(s, 10, 10, 0.1, 0), InvalidInput);
  CHECK_THROWS_AS(frame_posture(s, 10, 10, 0.1, 1.5), InvalidInput);
  Skeleton nan = s;
  nan(3, 1) = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_AS(frame_posture(nan, 10, 10), InvalidInput);
  const Skeleton point = Skeleton::Zero();
  CHECK_THROWS_AS(frame_posture(point, 10, 10), InvalidInput);
}
