// SPDX-License-Identifier: GPL-3.0-or-later
// Self-occlusion morphing end to end (thesis ch. 6): a generated calibration silhouette,
// triangulated with the bundled airplane, posed with the right hand in front of (or behind) the
// torso, interpolated and rendered with every body part in its own colour. Where the forearm and
// the torso overlap, the visible colour must be the nearer part's, in every frame; drawn in
// triangle order instead (no depth), some overlap pixels show the wrong part, so the check can
// fail.
#include <catch2/catch.hpp>

#include <algorithm>
#include <string>
#include <vector>

#include "core/deform/body_part.h"
#include "core/deform/capsule_silhouette.h"
#include "core/deform/frame_posture.h"
#include "core/deform/pose_deformer.h"
#include "core/interpolation/arap_interpolator.h"
#include "core/posture/procedural_motion.h"
#include "core/refinement/compatible_refinement.h"
#include "core/render/morph_renderer.h"
#include "core/triangulation/check_compatible_mesh.h"
#include "core/triangulation/compatible_triangulation.h"
#include "core/triangulation/correspondence.h"
#include "formats/silhouette.h"

using namespace morphkit;

namespace {

constexpr int kSize = 256;

// Whether point (x, y) is inside counter-clockwise triangle f of V (or on its edge).
bool inside(const Points2& V, const Triangles& F, Eigen::Index f, double x, double y) {
  for (int k = 0; k < 3; ++k) {
    const Eigen::RowVector2d a = V.row(F(f, k)), b = V.row(F(f, (k + 1) % 3));
    if ((b.x() - a.x()) * (y - a.y()) - (b.y() - a.y()) * (x - a.x()) < 0) return false;
  }
  return true;
}

struct OrderCheck {
  int overlap_pixels = 0;  // pixels deep inside both a forearm and a torso triangle, all frames
  int wrong = 0;           // of those, pixels not showing the expected part's colour
  int frames_with_overlap = 0;
};

// Renders 9 frames of `posed` by part and compares the overlap pixels with `front`'s colour.
OrderCheck check_order(const CompatibleMesh& posed, bool use_depth, int front) {
  const ArapInterpolator arap(posed);
  RenderOptions o;
  o.width = o.height = kSize;
  o.view = {-0.5, -0.5, kSize - 0.5, kSize - 0.5};
  o.fill = Fill::color_by;
  o.color_by = ColorBy::part;
  TriangleLayers layers = posed.layers;
  if (!use_depth) layers.depth.resize(0);
  const MorphRenderer renderer(posed.triangles, posed.source, posed.target, layers, o);
  const Rgba8 expected = colormap(ColorScale::categorical, front);
  OrderCheck c;
  for (int i = 0; i <= 8; ++i) {
    const double t = i / 8.0;
    const Points2 V = arap.evaluate(t);
    const RgbaImage image = renderer.render(V, t);
    // Pixel masks of the forearm, the torso and every other part (centres inside a triangle).
    std::vector<char> arm(kSize * kSize, 0), torso(kSize * kSize, 0), other(kSize * kSize, 0);
    for (Eigen::Index f = 0; f < posed.triangles.rows(); ++f) {
      const int part = posed.layers.part[f];
      std::vector<char>& mark = part == body_part::torso           ? torso
                                : part == body_part::forearm_right ? arm
                                                                   : other;
      double lo[2] = {1e300, 1e300}, hi[2] = {-1e300, -1e300};
      for (int k = 0; k < 3; ++k) {
        for (int d = 0; d < 2; ++d) {
          lo[d] = std::min(lo[d], V(posed.triangles(f, k), d));
          hi[d] = std::max(hi[d], V(posed.triangles(f, k), d));
        }
      }
      for (int r = std::max(0, int(lo[1])); r <= std::min(kSize - 1, int(hi[1]) + 1); ++r) {
        for (int col = std::max(0, int(lo[0])); col <= std::min(kSize - 1, int(hi[0]) + 1);
             ++col) {
          if (inside(V, posed.triangles, f, col, r)) mark[r * kSize + col] = 1;
        }
      }
    }
    // The overlap, shrunk by a pixel so that no anti-aliased edge pixel is judged: the pixel and
    // its 8 neighbours in both the forearm and the torso, and none of them in another part.
    const auto everywhere = [&](const std::vector<char>& m, int i, bool value) {
      const int r = i / kSize, col = i % kSize;
      for (int dr = -1; dr <= 1; ++dr) {
        for (int dc = -1; dc <= 1; ++dc) {
          const int rr = r + dr, cc = col + dc;
          if (rr < 0 || cc < 0 || rr >= kSize || cc >= kSize) return false;
          if ((m[rr * kSize + cc] != 0) != value) return false;
        }
      }
      return true;
    };
    int here = 0;
    for (int i = 0; i < kSize * kSize; ++i) {
      if (!everywhere(arm, i, true) || !everywhere(torso, i, true) || !everywhere(other, i, false))
        continue;
      ++here;
      const Rgba8 seen = image.at(i % kSize, i / kSize);
      if (seen.r != expected.r || seen.g != expected.g || seen.b != expected.b) ++c.wrong;
    }
    c.overlap_pixels += here;
    c.frames_with_overlap += here > 0;
  }
  return c;
}

}  // namespace

TEST_CASE("occlusion order: the nearer body part is visible in every frame of the morph",
          "[deform][render]") {
  // Calibration: posture-sim's "calibrate" motion, drawn as posture-sim --silhouette does.
  ProceduralMotionOptions motion;
  motion.kind = "calibrate";
  motion.seconds = 0.2;
  const Skeleton calibration = procedural_motion(motion).front();
  const JointCamera camera = frame_posture(calibration, kSize, kSize);
  CapsuleFigure figure;
  figure.limb_radius = 0.05 * camera.scale, figure.head_radius = 0.11 * camera.scale;
  const Joints2 rest_joints = camera.project(calibration);
  const SilhouetteMask mask = render_capsule_silhouette(rest_joints, kSize, kSize, figure);
  const Points2 human =
      trace_silhouette(GreyImage{kSize, kSize, mask.pixels}, SilhouetteOptions{}, "calibration");
  const Points2 airplane =
      read_silhouette(std::string(MORPHKIT_TESTDATA_DIR) + "/silhouettes/airplane.png", {})
          .polygon;
  const Correspondence c = automatic_correspondence(human, airplane, 96);
  CompatibleRefinementOptions refine;
  refine.max_edge = 8;
  const CompatibleMesh mesh =
      refine_compatible_mesh(compatible_triangulation(c.source, c.target), refine).mesh;

  // The occluded posture: "reach" with the right hand in front of the belly (frame 60).
  motion.kind = "reach";
  motion.seconds = 2.1;
  const Skeleton reach = procedural_motion(motion)[60];
  const PoseDeformer deformer(mesh.source, mesh.triangles, rest_joints);
  const auto posed_mesh = [&](const Skeleton& pose) {
    const PoseDeformation d = deformer.deform(camera.project(pose), -pose.col(2));
    CompatibleMesh posed = mesh;
    posed.source = d.vertices;
    posed.layers.depth = d.depth;
    posed.layers.part = d.part;
    for (int p = 0; p < kBodyPartCount; ++p) posed.layers.part_names.emplace_back(body_part_name(p));
    INFO("inverted triangles after deformation: " << d.inverted);
    REQUIRE(d.inverted == 0);
    const MeshValidity valid = check_compatible_mesh(posed);
    INFO(valid.problem);
    REQUIRE(valid.ok);
    return posed;
  };

  // Behind: the same picture, the right arm 0.5 m farther from the camera than the body.
  Skeleton behind = reach;
  for (int j : {9, 10, 11}) behind(j, 2) += 0.5;
  const CompatibleMesh in_front = posed_mesh(reach), in_back = posed_mesh(behind);

  const OrderCheck front = check_order(in_front, true, body_part::forearm_right);
  const OrderCheck back = check_order(in_back, true, body_part::torso);
  INFO("front: " << front.overlap_pixels << " overlap pixels in " << front.frames_with_overlap
                 << " frames, " << front.wrong << " wrong; behind: " << back.overlap_pixels
                 << " in " << back.frames_with_overlap << " frames, " << back.wrong << " wrong");
  CHECK(front.frames_with_overlap >= 2);
  CHECK(front.overlap_pixels >= 50);
  CHECK(back.overlap_pixels == front.overlap_pixels);  // the same geometry, only depth differs
  CHECK(front.wrong == 0);
  CHECK(back.wrong == 0);

  // Without depth the triangles are drawn in index order, the same for both postures, so at
  // least one of them shows the wrong part somewhere.
  const OrderCheck front_flat = check_order(in_front, false, body_part::forearm_right);
  const OrderCheck back_flat = check_order(in_back, false, body_part::torso);
  INFO("without depth: " << front_flat.wrong << " and " << back_flat.wrong << " wrong pixels");
  CHECK(front_flat.wrong + back_flat.wrong > 0);
}
