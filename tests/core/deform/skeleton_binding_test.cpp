// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/deform/skeleton_binding.h"

#include <catch2/catch.hpp>
#include <limits>

#include "core/deform/body_part.h"
#include "core/errors.h"
#include "deform_test_support.h"

using namespace morphkit;

TEST_CASE("skeleton binding: rigid or blended between two bones, weights consistent", "[deform]") {
  const test::CalibrationFigure& fx = test::calibration_figure();
  const SkeletonBinding b = bind_skeleton(fx.mesh.V, fx.mesh.F, fx.joints, 0.35);
  const Eigen::Index nv = fx.mesh.V.rows();
  REQUIRE(b.rigid.size() == nv);
  int blended = 0;
  for (Eigen::Index v = 0; v < nv; ++v) {
    CHECK(b.bone1[v] >= 1);
    CHECK(b.bone1[v] < kJointCount);
    if (b.rigid[v] > 0) {
      CHECK(b.bone1[v] == b.rigid[v]);
      CHECK(b.bone2[v] == b.rigid[v]);
      CHECK(b.weight1[v] == 1);
    } else {
      ++blended;
      CHECK(b.bone1[v] != b.bone2[v]);
      CHECK(b.weight1[v] > 0);
      CHECK(b.weight1[v] < 1);
    }
  }
  CHECK(blended > 0);
  CHECK(blended < nv);
  // The dominant bone holds the largest summed weight of the triangle's corners.
  for (Eigen::Index f = 0; f < fx.mesh.F.rows(); ++f) {
    Eigen::VectorXd sum = Eigen::VectorXd::Zero(kJointCount);
    for (int c = 0; c < 3; ++c) {
      const int v = fx.mesh.F(f, c);
      sum[b.bone1[v]] += b.weight1[v];
      sum[b.bone2[v]] += 1 - b.weight1[v];
    }
    CHECK(sum[b.triangle_bone[f]] == sum.maxCoeff());
    CHECK(b.triangle_part[f] == body_part_of_bone(b.triangle_bone[f]));
  }
}

TEST_CASE("skeleton binding: the middle of a limb is rigid to its bone", "[deform]") {
  const test::CalibrationFigure& fx = test::calibration_figure();
  const SkeletonBinding b = bind_skeleton(fx.mesh.V, fx.mesh.F, fx.joints, 0.35);
  for (const char* bone : {"ElbowLeft", "WristRight", "KneeLeft", "AnkleRight"}) {
    const int j = joint_index(bone);
    const Eigen::RowVector2d mid = 0.5 * (fx.joints.row(j) + fx.joints.row(kJointParent[j]));
    Eigen::Index nearest = 0;
    (fx.mesh.V.rowwise() - mid).rowwise().squaredNorm().minCoeff(&nearest);
    INFO(bone);
    CHECK(b.rigid[nearest] == j);
  }
}

TEST_CASE("skeleton binding: blend width 0 binds every vertex rigidly", "[deform]") {
  const test::CalibrationFigure& fx = test::calibration_figure();
  const SkeletonBinding hard = bind_skeleton(fx.mesh.V, fx.mesh.F, fx.joints, 0.0);
  CHECK((hard.rigid.array() > 0).all());
  CHECK(hard.bone1 == hard.rigid);
  CHECK((hard.weight1.array() == 1).all());
  // Wider bands blend more vertices.
  const SkeletonBinding narrow = bind_skeleton(fx.mesh.V, fx.mesh.F, fx.joints, 0.1);
  const SkeletonBinding wide = bind_skeleton(fx.mesh.V, fx.mesh.F, fx.joints, 0.5);
  CHECK((narrow.rigid.array() == 0).count() < (wide.rigid.array() == 0).count());
}

TEST_CASE("skeleton binding: no vertex is blended across the background", "[deform]") {
  // Knock-kneed: the knees' capsules 6 px apart. No left-leg vertex may involve a right-leg bone.
  Joints2 joints = test::calibration_joints();
  joints.row(joint_index("KneeLeft")) << 137.5, 190;
  joints.row(joint_index("KneeRight")) << 117.5, 190;
  const SilhouetteMask mask = render_capsule_silhouette(joints, test::kFrame, test::kFrame);
  const test::GridMesh mesh = test::grid_mesh(mask, 3);
  const SkeletonBinding b = bind_skeleton(mesh.V, mesh.F, joints, 0.35);
  const int right_leg[] = {joint_index("KneeRight"), joint_index("AnkleRight"),
                           joint_index("FootRight")};
  int checked = 0;
  for (Eigen::Index v = 0; v < mesh.V.rows(); ++v) {
    if (!(mesh.V(v, 0) > 127.5 && mesh.V(v, 1) > 165)) continue;
    ++checked;
    for (int j : right_leg) {
      CHECK(b.bone1[v] != j);
      CHECK(b.bone2[v] != j);
    }
  }
  CHECK(checked > 50);
}

TEST_CASE("skeleton binding: bad input throws", "[deform]") {
  const test::CalibrationFigure& fx = test::calibration_figure();
  CHECK_THROWS_AS(bind_skeleton(fx.mesh.V, fx.mesh.F, fx.joints, 0.6), InvalidInput);
  CHECK_THROWS_AS(bind_skeleton(fx.mesh.V, fx.mesh.F, fx.joints, -0.1), InvalidInput);
  CHECK_THROWS_AS(bind_skeleton(Points2(0, 2), Triangles(0, 3), fx.joints, 0.3), InvalidInput);
  Triangles F = fx.mesh.F;
  F(0, 0) = static_cast<int>(fx.mesh.V.rows());
  CHECK_THROWS_AS(bind_skeleton(fx.mesh.V, F, fx.joints, 0.3), InvalidInput);
  Joints2 nan = fx.joints;
  nan(4, 0) = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_AS(bind_skeleton(fx.mesh.V, fx.mesh.F, nan, 0.3), InvalidInput);
}
