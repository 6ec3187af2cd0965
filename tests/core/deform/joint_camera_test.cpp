// SPDX-License-Identifier: GPL-3.0-or-later
// fit_joint_camera(): exact recovery of known cameras, offset-only fits, degenerate input.
#include "core/deform/joint_camera.h"

#include <catch2/catch.hpp>

#include "core/errors.h"
#include "deform_test_support.h"

using namespace morphkit;

namespace {

// A standing figure in metres, about 2.5 m in front of the camera, z varying per joint.
Skeleton standing_posture() {
  const Joints2 px = test::calibration_joints();
  Skeleton s;
  for (int j = 0; j < kJointCount; ++j) {
    s.row(j) << (px(j, 0) - 128) / 100, -(px(j, 1) - 128) / 100, 2.5 + 0.03 * (j % 7) - 0.1;
  }
  return s;
}

}  // namespace

TEST_CASE("joint camera: fit recovers an orthographic camera exactly", "[deform]") {
  const Skeleton s = standing_posture();
  JointCamera truth;
  truth.scale = 123.5;
  truth.offset << 130.25, 97.5;
  const Joints2 px = truth.project(s);
  CHECK(px(3, 1) < px(0, 1));  // the head is above the hips: y down in pixels
  const JointCamera fit = fit_joint_camera(s, px, CameraModel::orthographic);
  CHECK(fit.model == CameraModel::orthographic);
  CHECK(std::abs(fit.scale - truth.scale) < 1e-9);
  CHECK((fit.offset - truth.offset).norm() < 1e-9);
  CHECK(camera_rms_residual(fit, s, px) < 1e-9);
}

TEST_CASE("joint camera: fit recovers a pinhole camera exactly", "[deform]") {
  const Skeleton s = standing_posture();
  JointCamera truth;
  truth.model = CameraModel::pinhole;
  truth.scale = 525;
  truth.offset << 160, 120;
  const Joints2 px = truth.project(s);
  CHECK((px.row(5).transpose() - truth.project(Eigen::Vector3d(s.row(5).transpose()))).norm() == 0);
  const JointCamera fit = fit_joint_camera(s, px, CameraModel::pinhole);
  CHECK(std::abs(fit.scale - truth.scale) < 1e-9);
  CHECK((fit.offset - truth.offset).norm() < 1e-9);
  CHECK(camera_rms_residual(fit, s, px) < 1e-9);
}

TEST_CASE("joint camera: a fixed scale fits only the offset, the mean residual", "[deform]") {
  const Skeleton s = standing_posture();
  JointCamera truth;
  truth.scale = 100;
  truth.offset << 50, 60;
  Joints2 px = truth.project(s);
  // Alternating +-1 pixel noise in x averages out: the offset is still exact.
  for (int j = 0; j < kJointCount; ++j) px(j, 0) += j % 2 ? 1.0 : -1.0;
  const JointCamera fit = fit_joint_camera(s, px, CameraModel::orthographic, 100);
  CHECK(fit.scale == 100);
  CHECK((fit.offset - truth.offset).norm() < 1e-9);
  CHECK(std::abs(camera_rms_residual(fit, s, px) - 1.0) < 1e-9);
  // A wrong fixed scale is kept, and shows in the residual.
  const JointCamera wrong = fit_joint_camera(s, truth.project(s), CameraModel::orthographic, 80);
  CHECK(wrong.scale == 80);
  CHECK(camera_rms_residual(wrong, s, truth.project(s)) > 1.0);
}

TEST_CASE("joint camera: degenerate or impossible input throws", "[deform]") {
  const Skeleton s = standing_posture();
  const Joints2 px = JointCamera{CameraModel::orthographic, 100, {10, 10}}.project(s);
  Skeleton point = Skeleton::Zero();
  point.col(2).setConstant(2);
  CHECK_THROWS_AS(fit_joint_camera(point, px, CameraModel::orthographic), InvalidInput);
  CHECK_THROWS_AS(fit_joint_camera(point, px, CameraModel::pinhole), InvalidInput);
  // A mirrored picture needs a negative scale.
  Joints2 mirrored = px;
  mirrored.col(0) = -mirrored.col(0);
  mirrored.col(1) = -mirrored.col(1);
  CHECK_THROWS_AS(fit_joint_camera(s, mirrored, CameraModel::orthographic), InvalidInput);
  Skeleton behind = s;
  behind(7, 2) = -0.5;
  CHECK_THROWS_WITH(fit_joint_camera(behind, px, CameraModel::pinhole),
                    Catch::Matchers::Contains("HandLeft"));
  const JointCamera pinhole{CameraModel::pinhole, 500, Eigen::Vector2d::Zero()};
  CHECK_THROWS_WITH(pinhole.project(behind), Catch::Matchers::Contains("HandLeft"));
  CHECK_THROWS_AS(fit_joint_camera(s, px, CameraModel::orthographic, -1), InvalidInput);
  Joints2 nan = px;
  nan(2, 1) = std::nan("");
  CHECK_THROWS_AS(fit_joint_camera(s, nan, CameraModel::orthographic), InvalidInput);
}
