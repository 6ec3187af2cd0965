// SPDX-License-Identifier: GPL-3.0-or-later
// Self-occlusion morphing end to end (thesis ch. 6): a generated calibration silhouette,
// triangulated with the bundled airplane, posed with the right hand in front of (or behind) the
// torso, interpolated and rendered with every body part in its own colour. Where the forearm and
// the torso overlap, the visible colour must be the nearer part's, in every frame; drawn in
// triangle order instead (no depth), some overlap pixels show the wrong part, so the check can
// fail.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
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

// The alpha of each pixel (row-major) when only the triangles f with keep(part, depth) are
// drawn at vertices V.
template <class Keep>
std::vector<std::uint8_t> coverage(const CompatibleMesh& posed, const Points2& V, double t,
                                   Keep keep) {
  std::vector<int> rows;
  for (Eigen::Index f = 0; f < posed.triangles.rows(); ++f) {
    if (keep(posed.layers.part[f], posed.layers.depth[f])) rows.push_back(static_cast<int>(f));
  }
  std::vector<std::uint8_t> alpha(kSize * kSize, 0);
  if (rows.empty()) return alpha;
  Triangles F(static_cast<Eigen::Index>(rows.size()), 3);
  for (std::size_t k = 0; k < rows.size(); ++k)
    F.row(static_cast<Eigen::Index>(k)) = posed.triangles.row(rows[k]);
  RenderOptions o;
  o.width = o.height = kSize;
  o.view = {-0.5, -0.5, kSize - 0.5, kSize - 0.5};
  const RgbaImage image = MorphRenderer(F, posed.source, posed.target, {}, o).render(V, t);
  for (int i = 0; i < kSize * kSize; ++i)
    alpha[i] = image.pixels[4 * static_cast<std::size_t>(i) + 3];
  return alpha;
}

struct OrderCheck {
  int overlap_pixels = 0;  // pixels deep inside both a forearm and a torso triangle, all frames
  int wrong = 0;           // of those, pixels not showing the expected part's colour
  int frames_with_overlap = 0;
};

// Renders 9 frames of `posed` by part and compares the pixels that parts `a` and `b` both cover
// fully, and no part that could be in front of `front` touches, with `front`'s colour.
OrderCheck check_order(const CompatibleMesh& posed, bool use_depth, int a, int b, int front) {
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
  double front_far = 1e300;
  for (Eigen::Index f = 0; f < posed.triangles.rows(); ++f) {
    if (posed.layers.part[f] == front) front_far = std::min(front_far, posed.layers.depth[f]);
  }
  OrderCheck c;
  for (int i = 0; i <= 8; ++i) {
    const double t = i / 8.0;
    const Points2 V = arap.evaluate(t);
    const RgbaImage image = renderer.render(V, t);
    // Coverage of parts a and b, and of every other part that may be drawn over the front part
    // (at least as near as its farthest triangle; parts behind it cannot hide it), each drawn
    // alone with the renderer's own 4 x 4 samples: alpha 255 = every sample covered, 0 = none.
    const std::vector<std::uint8_t> full_a =
        coverage(posed, V, t, [&](int p, double) { return p == a; });
    const std::vector<std::uint8_t> full_b =
        coverage(posed, V, t, [&](int p, double) { return p == b; });
    const std::vector<std::uint8_t> over = coverage(
        posed, V, t, [&](int p, double depth) { return p != a && p != b && depth >= front_far; });
    int here = 0;
    for (int i = 0; i < kSize * kSize; ++i) {
      if (full_a[i] != 255 || full_b[i] != 255 || over[i] != 0) continue;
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
  const Joints2 rest_joints = camera.project(calibration);
  const SilhouetteMask mask =
      render_capsule_silhouette(rest_joints, kSize, kSize, capsule_figure(camera));
  const Points2 human =
      trace_silhouette(GreyImage{kSize, kSize, mask.pixels}, SilhouetteOptions{}, "calibration");
  const Points2 airplane =
      read_silhouette(std::string(MORPHKIT_TESTDATA_DIR) + "/silhouettes/airplane.png", {}).polygon;
  const Correspondence c = automatic_correspondence(human, airplane, 96);
  CompatibleRefinementOptions refine;
  // Edges of at most 12 pixels (2.7 times faster than 8, with the same overlaps and results).
  refine.max_edge = 12;
  // A low target: with short edges it is met quickly, where 20 degrees is out of reach on this
  // pair and would keep the refinement going for minutes.
  refine.min_angle_deg = 7;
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
    for (int p = 0; p < kBodyPartCount; ++p)
      posed.layers.part_names.emplace_back(body_part_name(p));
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

  using namespace body_part;
  const OrderCheck front = check_order(in_front, true, forearm_right, torso, forearm_right);
  const OrderCheck back = check_order(in_back, true, forearm_right, torso, torso);
  INFO("front: " << front.overlap_pixels << " overlap pixels in " << front.frames_with_overlap
                 << " frames, " << front.wrong << " wrong; behind: " << back.overlap_pixels
                 << " in " << back.frames_with_overlap << " frames, " << back.wrong << " wrong");
  CHECK(front.frames_with_overlap >= 2);
  CHECK(front.overlap_pixels >= 50);
  // The same geometry, but the pixels a third part may cover (and so are not checked) depend on
  // which part is in front: close to, not exactly, the same count.
  CHECK(back.overlap_pixels >= 50);
  CHECK(std::abs(back.overlap_pixels - front.overlap_pixels) <= front.overlap_pixels / 20);
  CHECK(front.wrong == 0);
  CHECK(back.wrong == 0);

  // Without depth the triangles are drawn in index order, the same for both postures, so at
  // least one of them shows the wrong part somewhere.
  const OrderCheck front_flat = check_order(in_front, false, forearm_right, torso, forearm_right);
  const OrderCheck back_flat = check_order(in_back, false, forearm_right, torso, torso);
  INFO("without depth: " << front_flat.wrong << " and " << back_flat.wrong << " wrong pixels");
  CHECK(front_flat.wrong + back_flat.wrong > 0);

  // posture-sim's other occlusions: the left hand behind the back, and the arms crossed.
  for (const char* kind : {"hide", "cross"}) {
    motion.kind = kind;
    const CompatibleMesh posed = posed_mesh(procedural_motion(motion)[60]);
    const bool hide = std::string(kind) == "hide";
    const int a = hide ? forearm_left : forearm_right, b = hide ? torso : forearm_left;
    const OrderCheck c = check_order(posed, true, a, b, hide ? torso : forearm_right);
    INFO(kind << ": " << c.overlap_pixels << " overlap pixels in " << c.frames_with_overlap
              << " frames, " << c.wrong << " wrong");
    CHECK(c.overlap_pixels >= 20);
    CHECK(c.wrong == 0);
  }
}
