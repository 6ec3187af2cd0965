// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// An orthographic camera that frames a posture in a picture (for generated silhouettes).
#include "core/deform/capsule_silhouette.h"
#include "core/deform/joint_camera.h"

namespace morphkit {

/// The orthographic JointCamera that centres the posture's projected joints, padded by `pad`
/// metres on every side (room for limb and head radii), in a width by height picture and scales
/// them so that the padded box fills `fill` (0..1] of the picture in its tighter direction.
/// @throws InvalidInput for a non-positive size, pad < 0, fill outside (0, 1] or a non-finite
///   or single-point posture.
JointCamera frame_posture(const Skeleton& posture, int width, int height, double pad = 0.15,
                          double fill = 0.9);

/// The capsule figure of a person seen by `camera` (orthographic): limbs 5 cm and the head 11 cm
/// in radius, in pixels at the camera's scale (posture-sim --silhouette).
CapsuleFigure capsule_figure(const JointCamera& camera);

}  // namespace morphkit
