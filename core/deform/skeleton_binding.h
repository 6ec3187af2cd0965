// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Skinning weights of a calibration mesh on its 2D skeleton (self-occlusion morphing, thesis
/// ch. 6): each vertex is bound to one bone, or blended between two near a joint.
#include <Eigen/Core>

#include "core/deform/joint_camera.h"
#include "core/geometry/polygon.h"

namespace morphkit {

/// Bones are numbered by their child joint j in 1..19 (the segment kJointParent[j] -> j).
struct SkeletonBinding {
  Eigen::VectorXi bone1;          ///< #V the nearest seen bone
  Eigen::VectorXi bone2;          ///< #V the blending bone (bone1 when the vertex is rigid)
  Eigen::VectorXd weight1;        ///< #V weight of bone1 in (0, 1], 1 when rigid; bone2 has 1 - it
  Eigen::VectorXi rigid;          ///< #V the bone a vertex is rigidly bound to, 0 in a blend band
  Eigen::VectorXi triangle_bone;  ///< #F dominant bone: the largest summed weight of its corners
  Eigen::VectorXi triangle_part;  ///< #F body part of the dominant bone (body_part.h)
};

/// Binds each vertex to the nearest bone segment of the skeleton among those it "sees" (the
/// straight line to the bone's closest point stays within a quarter of a sample step of the
/// mesh, sampled every half mean edge length), so that no vertex is bound or blended across the
/// background; with no bone seen, the nearest. The second nearest seen bone m, if within
/// blend_width times the longest bone of the nearest, sets the blend coordinate s: for bones
/// sharing a joint J, s = (p - J) . n with n the unit difference of the two bone directions
/// leaving J (signed distance to their bisector); otherwise the difference of the two distances.
/// Where |s| < w = blend_width * (shorter bone length) the weights are smoothstep((s + w) / 2w)
/// and its complement; elsewhere the vertex is rigidly bound. Ties of the dominant bone go to the
/// lower bone.
/// @param rest  #V by 2 mesh vertices (pixels); F  #F by 3 triangles; joints  the skeleton in
///   the same frame; blend_width  in [0, 0.5], 0 binds every vertex rigidly.
/// @throws InvalidInput if the mesh is empty, an index is out of range, a value is not finite or
///   blend_width is outside [0, 0.5].
SkeletonBinding bind_skeleton(const Points2& rest, const Triangles& F, const Joints2& joints,
                              double blend_width);

}  // namespace morphkit
