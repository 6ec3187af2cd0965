// SPDX-License-Identifier: GPL-3.0-or-later
// PoseDeformer on a grid mesh of the capsule calibration figure: exact at the calibration pose,
// rigid parts stay rigid, a forearm folded across the body overlaps the torso in front of it,
// and random poses deform without folds inside a part.
#include "core/deform/pose_deformer.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "core/deform/body_part.h"
#include "core/errors.h"
#include "core/geometry/pi.h"
#include "deform_test_support.h"

using namespace morphkit;

namespace {

using test::Depth;
using test::pose;
using test::rotate;

// The right forearm and hand turned about the elbow so that they cross the belly.
Joints2 folded_arm(const Joints2& rest, double degrees) {
  Depth local = Depth::Zero();
  local[joint_index("WristRight")] = -degrees * kPi / 180;
  return pose(rest, local, Depth::Ones(), Eigen::RowVector2d::Zero());
}

Depth folded_arm_depth() {
  Depth d = Depth::Zero();
  d[joint_index("WristRight")] = d[joint_index("HandRight")] = 1;
  return d;
}

}  // namespace

TEST_CASE("pose deformer: the calibration pose returns the rest mesh exactly", "[deform]") {
  const test::CalibrationFigure& fx = test::calibration_figure();
  const PoseDeformer deformer(fx.mesh.V, fx.mesh.F, fx.joints);
  const PoseDeformation d = deformer.deform(fx.joints, Depth::Zero());
  CHECK((d.vertices - fx.mesh.V).cwiseAbs().maxCoeff() < 1e-9);
  CHECK(d.inverted == 0);
  CHECK(d.overlapping_parts.empty());
  CHECK(d.part == deformer.triangle_parts());
  // Every part is present, and a blend zone exists but does not swallow the mesh.
  for (int part = 0; part < kBodyPartCount; ++part) {
    CHECK((d.part.array() == part).count() > 0);
  }
  // Bands of 0.35 of the shorter bone on each side of a joint leave every limb bone's middle
  // rigid; the short torso bones are blended almost everywhere.
  const auto blend = (deformer.rigid_bone().array() == 0).count();
  CHECK(blend > 0);
  CHECK(blend < 3 * fx.mesh.V.rows() / 4);
  for (const char* bone : {"Head", "ElbowLeft", "WristLeft", "ElbowRight", "WristRight", "KneeLeft",
                           "AnkleLeft", "KneeRight", "AnkleRight"}) {
    INFO(bone);
    CHECK((deformer.rigid_bone().array() == joint_index(bone)).count() > 10);
  }
}

TEST_CASE("pose deformer: a knee is never blended with the other leg across the background",
          "[deform]") {
  // Knock-kneed calibration: the knees 20 px apart, a 6 px gap between their capsules, so that
  // the inner side of each thigh is nearer the other thigh's bone than to any other bone of its
  // own leg, and by less than a blend band: plain Euclidean binding would blend across the gap.
  Joints2 joints = test::calibration_joints();
  joints.row(joint_index("KneeLeft")) << 137.5, 190;
  joints.row(joint_index("KneeRight")) << 117.5, 190;
  const SilhouetteMask mask = render_capsule_silhouette(joints, test::kFrame, test::kFrame);
  const test::GridMesh mesh = test::grid_mesh(mask, 3);
  const PoseDeformer deformer(mesh.V, mesh.F, joints);
  Depth local = Depth::Zero();
  local[joint_index("KneeRight")] = 40 * kPi / 180;
  const Joints2 posed = pose(joints, local, Depth::Ones(), Eigen::RowVector2d::Zero());
  const PoseDeformation d = deformer.deform(posed, Depth::Zero());
  double left_leg_moved = 0;
  int left_leg = 0;
  for (Eigen::Index v = 0; v < mesh.V.rows(); ++v) {
    if (mesh.V(v, 0) > 127.5 && mesh.V(v, 1) > 165) {
      ++left_leg;
      left_leg_moved = std::max(left_leg_moved, (d.vertices.row(v) - mesh.V.row(v)).norm());
    }
  }
  REQUIRE(left_leg > 50);
  CHECK(left_leg_moved < 1e-6);
  CHECK(d.inverted_inside_part == 0);
}

TEST_CASE("pose deformer: rigidly bound vertices move by their bone's map exactly", "[deform]") {
  const test::CalibrationFigure& fx = test::calibration_figure();
  const PoseDeformer deformer(fx.mesh.V, fx.mesh.F, fx.joints);
  const Joints2 posed = folded_arm(fx.joints, 140);
  const PoseDeformation d = deformer.deform(posed, folded_arm_depth());
  const int wrist = joint_index("WristRight"), elbow = joint_index("ElbowRight");
  const Eigen::RowVector2d a = fx.joints.row(elbow), b = fx.joints.row(wrist);
  const Eigen::RowVector2d a2 = posed.row(elbow), b2 = posed.row(wrist);
  const double angle =
      std::atan2((b - a).x() * (b2 - a2).y() - (b - a).y() * (b2 - a2).x(), (b - a).dot(b2 - a2));
  const Eigen::RowVector2d t = 0.5 * (a2 + b2) - rotate(0.5 * (a + b), angle);
  std::vector<Eigen::Index> rigid;
  // Rigid in the result: bound to the wrist bone and not released by untangling.
  for (Eigen::Index v = 0; v < fx.mesh.V.rows(); ++v) {
    if (d.rigid[v] != wrist) continue;
    REQUIRE(deformer.rigid_bone()[v] == wrist);
    rigid.push_back(v);
    REQUIRE((d.vertices.row(v) - (rotate(fx.mesh.V.row(v), angle) + t)).norm() < 1e-9);
  }
  REQUIRE(rigid.size() > 10);
  for (std::size_t i = 0; i < rigid.size(); ++i) {
    for (std::size_t k = i + 1; k < rigid.size(); ++k) {
      const double rest = (fx.mesh.V.row(rigid[i]) - fx.mesh.V.row(rigid[k])).norm();
      const double now = (d.vertices.row(rigid[i]) - d.vertices.row(rigid[k])).norm();
      REQUIRE(std::abs(rest - now) < 1e-9);
    }
  }
}

TEST_CASE("pose deformer: a forearm folded across the body overlaps the torso in front",
          "[deform]") {
  const test::CalibrationFigure& fx = test::calibration_figure();
  const PoseDeformer deformer(fx.mesh.V, fx.mesh.F, fx.joints);
  for (const double degrees : {120.0, 135.0, 150.0}) {
    INFO("elbow turned by " << degrees << " degrees");
    const Joints2 posed = folded_arm(fx.joints, degrees);
    const Depth depth = folded_arm_depth();
    const PoseDeformation d = deformer.deform(posed, depth);
    CHECK(d.inverted_inside_part == 0);
    const std::pair<int, int> pair{body_part::torso, body_part::forearm_right};
    CHECK(std::find(d.overlapping_parts.begin(), d.overlapping_parts.end(), pair) !=
          d.overlapping_parts.end());
    CHECK(std::is_sorted(d.overlapping_parts.begin(), d.overlapping_parts.end()));
    double torso_max = -1e9, forearm_min = 1e9;
    for (Eigen::Index f = 0; f < d.part.size(); ++f) {
      if (d.part[f] == body_part::torso) torso_max = std::max(torso_max, d.depth[f]);
      if (d.part[f] == body_part::forearm_right) forearm_min = std::min(forearm_min, d.depth[f]);
    }
    CHECK(forearm_min > torso_max);
    const SilhouetteMask truth = render_capsule_silhouette(posed, test::kFrame, test::kFrame);
    std::vector<std::uint8_t> expected(truth.pixels.size());
    for (std::size_t i = 0; i < expected.size(); ++i) expected[i] = truth.pixels[i] != 0;
    const double iou =
        test::iou(test::rasterise(d.vertices, fx.mesh.F, test::kFrame, test::kFrame), expected);
    INFO("IoU " << iou << ", inverted " << d.inverted << " of " << fx.mesh.F.rows());
    CHECK(iou >= 0.8);
  }
}

TEST_CASE("pose deformer: random poses never fold a part and rarely fold a joint", "[deform]") {
  const test::CalibrationFigure& fx = test::calibration_figure();
  const PoseDeformer deformer(fx.mesh.V, fx.mesh.F, fx.joints);
  std::mt19937 rng(20261212);
  int worst = 0;
  double total = 0;
  for (int trial = 0; trial < 50; ++trial) {
    const auto [posed, depth] = test::random_pose(rng, fx.joints);
    PoseDeformation d;
    REQUIRE_NOTHROW(d = deformer.deform(posed, depth));
    CHECK(d.inverted_inside_part == 0);
    worst = std::max(worst, d.inverted);
    total += d.inverted;
  }
  const double triangles = static_cast<double>(fx.mesh.F.rows());
  INFO("random poses: inverted triangles worst " << worst << " of " << triangles << " ("
                                                 << 100.0 * worst / triangles << "%), mean "
                                                 << total / 50);
  CHECK(worst <= 0.01 * triangles);
}

TEST_CASE("pose deformer: bad input throws", "[deform]") {
  const test::CalibrationFigure& fx = test::calibration_figure();
  const test::GridMesh& m = fx.mesh;
  Triangles out_of_range = m.F;
  out_of_range(3, 1) = static_cast<int>(m.V.rows());
  CHECK_THROWS_AS(PoseDeformer(m.V, out_of_range, fx.joints), InvalidInput);
  CHECK_THROWS_AS(PoseDeformer(m.V, Triangles(0, 3), fx.joints), InvalidInput);
  Triangles clockwise = m.F;
  std::swap(clockwise(5, 1), clockwise(5, 2));
  CHECK_THROWS_WITH(PoseDeformer(m.V, clockwise, fx.joints),
                    Catch::Matchers::Contains("triangle 5"));
  Joints2 zero = fx.joints;
  zero.row(joint_index("HandLeft")) = zero.row(joint_index("WristLeft"));
  CHECK_THROWS_WITH(PoseDeformer(m.V, m.F, zero), Catch::Matchers::Contains("zero length"));
  Joints2 far = fx.joints;
  far(joint_index("HandLeft"), 0) += 100;
  CHECK_THROWS_WITH(PoseDeformer(m.V, m.F, far),
                    Catch::Matchers::Contains("joint 'HandLeft' is") &&
                        Catch::Matchers::Contains("pixels outside the calibration shape"));
  PoseDeformOptions wide;
  wide.blend_width = 0.7;
  CHECK_THROWS_AS(PoseDeformer(m.V, m.F, fx.joints, wide), InvalidInput);
  const PoseDeformer deformer(m.V, m.F, fx.joints);
  Joints2 nan = fx.joints;
  nan(4, 0) = std::nan("");
  CHECK_THROWS_AS(deformer.deform(nan, Depth::Zero()), InvalidInput);
}
