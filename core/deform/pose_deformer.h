// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Self-occlusion morphing (thesis chapter 6): the calibration silhouette mesh (arms away from
/// the body) is deformed by its 2D skeleton into an occluded pose, and every triangle gets a body
/// part and a depth so that a renderer can draw far to near.
#include <Eigen/Core>
#include <memory>
#include <utility>
#include <vector>

#include "core/deform/joint_camera.h"
#include "core/geometry/polygon.h"

namespace morphkit {

struct PoseDeformOptions {
  /// Half-width of the skinning blend band around each joint, as a fraction of the shorter
  /// adjacent bone's length, in [0, 0.5] (so the two bands of a bone never meet). 0: hard
  /// skinning, every vertex rigidly bound.
  double blend_width = 0.35;
  /// Local/global ARAP iterations on the blend-zone vertices (0: plain linear blend skinning).
  int arap_iterations = 20;
  /// Pixels a rest joint may lie outside the mesh (Kinect joints drift off thin limbs).
  double max_joint_outside = 15;
  /// Pixels^2 of intersection two parts' triangles need in total to count as overlapping, so
  /// that rounding along shared edges is not reported.
  double overlap_area = 0.5;
  /// Untangling rounds after the ARAP pass (0: off, the ARAP result is returned as it is); see
  /// PoseDeformer. It stops at the first round that leaves no inverted triangle.
  int untangle_rounds = 8;
  int untangle_iterations = 10;  ///< ARAP iterations per untangling round
};

struct PoseDeformation {
  Points2 vertices;      ///< #V by 2 deformed positions (pixel frame)
  Eigen::VectorXi part;  ///< #F body part of each triangle (body_part.h)
  /// #F drawing depth, larger in front: the mean joint_depth of the two joints of the
  /// triangle's dominant bone.
  Eigen::VectorXd depth;
  int inverted = 0;  ///< triangles with non-positive area in the result (after untangling)
  /// Of those, the triangles whose three vertices are all still rigidly bound to one bone in the
  /// result (`rigid` below; a rigid map cannot fold, so anything but 0 is a bug).
  int inverted_inside_part = 0;
  /// #V: the bone a vertex is rigidly bound to in this result (it moved by exactly that bone's
  /// map), or 0 for blend-zone vertices and for rigid vertices released by untangling. Equal to
  /// PoseDeformer::rigid_bone() when nothing was released.
  Eigen::VectorXi rigid;
  int inverted_before_untangle = 0;  ///< inverted triangles after the ARAP pass
  int untangle_rounds = 0;           ///< untangling rounds run (0: none was needed or allowed)
  int released_vertices = 0;         ///< rigid vertices released by untangling (in the result)
  /// Pairs (a < b) of body parts whose deformed triangles overlap by more than overlap_area,
  /// sorted: where the renderer's far-to-near order matters.
  std::vector<std::pair<int, int>> overlapping_parts;
};

/// Deforms a calibration mesh into postures of its skeleton. The constructor checks the input,
/// binds the mesh to the skeleton (bind_skeleton()) and factorises the ARAP system of the blend
/// bands; deform() moves each bone rigidly (rotation between the rest and posed directions,
/// midpoint onto midpoint), rigid vertices by their bone's map exactly, blend-band vertices by
/// linear blend skinning refined by ARAP (Sorkine and Alexa 2007) with the rigid vertices as
/// handles, untangles any folded triangles (Untangler) and reports overlapping parts
/// (part_overlaps()). docs/man/pose-deform.md, "The deformation", gives the details.
class PoseDeformer {
public:
  /// @param rest  #V by 2 calibration mesh vertices (pixels); need not be a disk
  /// @param F  #F by 3 triangles, each counter-clockwise (positive area2 on raw x, y)
  /// @param rest_joints  the calibration skeleton in the same pixel frame
  /// @throws InvalidInput if shapes mismatch, an index is out of range, a value is not finite, a
  ///   bone has zero length, a joint lies more than options.max_joint_outside pixels from every
  ///   triangle, a triangle is not CCW, or an option is out of range.
  /// @throws SolverError if the ARAP factorisation fails.
  PoseDeformer(Points2 rest, Triangles F, const Joints2& rest_joints,
               PoseDeformOptions options = {});
  ~PoseDeformer();
  PoseDeformer(PoseDeformer&&) noexcept;
  PoseDeformer& operator=(PoseDeformer&&) noexcept;

  /// @param posed_joints  the occluded pose's joints in the same pixel frame
  /// @param joint_depth  20 values, larger = nearer the camera
  /// At posed_joints == rest_joints the rest vertices are returned exactly.
  /// @throws InvalidInput if an input is not finite.
  PoseDeformation deform(const Joints2& posed_joints,
                         const Eigen::Matrix<double, kJointCount, 1>& joint_depth) const;

  const Eigen::VectorXi& triangle_parts() const;  ///< #F body part of each triangle (rest geometry)
  const Eigen::VectorXi& triangle_bones() const;  ///< #F dominant bone j in 1..19
  /// #V: the bone j in 1..19 a vertex is rigidly bound to, or 0 for blend-zone vertices.
  const Eigen::VectorXi& rigid_bone() const;

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace morphkit
