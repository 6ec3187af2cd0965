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

/// Binding (once, in the constructor). Each vertex goes to the nearest bone segment of the rest
/// skeleton among those it "sees" (the straight line to the bone's closest point stays on the
/// mesh), so that no vertex is bound or blended across the background. The second nearest seen
/// bone m sets its blend coordinate s: for bones sharing a joint J, s = (p - J) . n with n the unit
/// difference of the two bone directions leaving J (signed distance to their bisector); otherwise
/// s = the difference of the two distances. Where |s| < w = blend_width * (shorter bone length)
/// the weights are smoothstep((s + w) / 2w) and its complement; elsewhere the vertex is rigidly
/// bound. A triangle's dominant bone holds the largest summed weight of its three vertices (ties:
/// lower bone), and gives its part and depth.
/// Deforming. Bone j maps its rest segment onto the posed one by the rotation between their
/// directions and the translation of midpoint onto midpoint (lengths kept, so foreshortening is
/// shared by both ends). Rigid vertices move by their bone's map exactly; blend-zone vertices
/// start at linear blend skinning and are refined by ARAP (Sorkine and Alexa 2007: cotangent
/// weights, per-vertex rotations) with all rigid vertices as handles; the normal matrix of the
/// blend-zone vertices is factorised once, in the constructor.
/// Untangling. Where the rigid handles on the two sides of a crease overlap (an armpit closing,
/// an elbow bent far) the blend band has no room and ARAP folds it. Then, for up to
/// options.untangle_rounds rounds, each starting from the state with the fewest inverted
/// triangles so far: the vertices within k rings (round k) of every triangle inverted so far are
/// released, blend-zone and rigid alike, everything else staying fixed where it is; the inverted
/// triangles' weights are raised x8 and the released region is re-solved by weighted
/// per-triangle ARAP (energy sum_f w_f A_f |J_f - R_f|^2, factorised per round; a folded
/// triangle's R_f is its dominant bone's rotation), kept only if it reduces the inverted count;
/// then Gauss-Seidel sweeps move each released vertex with an inverted incident triangle the least
/// distance that brings every incident triangle to a positive height (0.2 of its rest height, or
/// less if its one-ring kernel is too small), or, with an empty kernel, to the point maximising the
/// smallest relative height (optimisation-based untangling), within 1.5 of its shortest incident
/// rest edge of where the round found it. Released vertices are no longer rigid
/// (PoseDeformation::rigid); vertices never released keep their bone's map exactly; at the
/// calibration posture nothing is inverted, so nothing runs.
/// Overlaps: a bounding-box grid, then exact clipped intersection areas.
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
