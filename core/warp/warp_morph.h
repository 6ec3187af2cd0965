// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Image morphing by warping (thesis 4.1.1-4.1.2): line segments or moving least squares.
#include <memory>
#include <vector>

#include "core/geometry/polygon.h"
#include "core/render/premultiplied_texture.h"
#include "core/render/rgba_image.h"
#include "core/warp/line_segment_warp.h"
#include "core/warp/mls_warp.h"

namespace morphkit {

enum class WarpMethod { beier_neely, mls };

struct WarpMorphOptions {
  WarpMethod method = WarpMethod::mls;  ///< Default MLS.
  BeierNeelyOptions lines;              ///< WarpMethod::beier_neely
  MlsOptions mls;                       ///< WarpMethod::mls (variant, alpha)
  /// Beier-Neely: both backward maps are evaluated exactly on the nodes of a grid every
  /// `grid_step` output pixels (and on the last row and column) and interpolated bilinearly in
  /// between; 1 evaluates every pixel exactly. MLS: the forward maps are evaluated on a grid
  /// every `grid_step` pixels of each image and inverted piecewise linearly (see WarpMorph).
  /// 1..64, default 8.
  int grid_step = 8;
  /// MLS only: true stores the per-node MLS coefficients once per morph (see MlsPrecomputed);
  /// false recomputes them every frame (same output, for benchmarks). Default true.
  bool precompute = true;
  bool opaque = false;                   ///< true: composite over `background`. Default off.
  Rgba8 background{255, 255, 255, 255};  ///< Default white.
};

/// Morphs a source image into a target image. The frame at t has the controls
/// c(t) = (1 - t) * source + t * target; each output pixel is mapped backwards to a position in
/// the source image and one in the target image, both images are sampled there bilinearly
/// (premultiplied alpha, clamped to the border) and blended (1 - t) * source + t * target, so
/// t = 0 shows the source image and t = 1 the target.
///
/// Beier-Neely: the backward maps are the line-segment warps from the frame segments c(t) to the
/// source and to the target segments, evaluated on grid nodes of the output.
///
/// MLS: the MLS weights (eq. 4.7) depend on the distance from a point to the p side of the fit,
/// so a backward warp with p = c(t) would need all of them again at every t. Instead each image
/// is deformed forwards, with p = its own controls (fixed) and q = c(t). Its grid nodes (every
/// grid_step pixels of that image, and around it as far as the controls move plus two cells)
/// and their MLS coefficients (weights, p*, p^_i, A_i folded into one linear combination per
/// node: see MlsPrecomputed) are computed once, in the constructor; a frame only evaluates
/// f_t(v_k) = sum_i coef_ik c_i(t), O(#P) per node with no distance or power. The backward map
/// is the exact inverse of the piecewise-linear forward map: the deformed grid cells (two
/// triangles each) are rasterised into the output and each covered pixel gets its position in
/// the image by barycentric interpolation. Where the deformed grid folds, the cell drawn last
/// wins; output pixels that no deformed cell covers (beyond the margin) are mapped by the exact
/// backward MLS from c(t) to the image's controls instead. So an MLS frame is the inverse of MLS
/// from each image's controls to the frame's (not the backward MLS of the frame controls, a
/// different, equally valid warp); like it, it takes every control point exactly onto the frame
/// control point (exactly where the control is a grid node, otherwise to within the piecewise-
/// linear error), is the identity for unmoved controls and is exactly the motion when all
/// controls undergo one rigid motion (similarity, affine map for those variants).
///
/// Coordinates are pixels of the source image with the centre of pixel (c, r) at (c, r), y down;
/// target controls are in the target image's pixels (the same when the sizes agree). An output of
/// w x h pixels shows the source image's frame: output pixel centre (c, r) is at frame point
/// ((c + 0.5) * W / w - 0.5, (r + 0.5) * H / h - 0.5) for a W x H source image.
/// Thread safety: render() is const and may run concurrently.
class WarpMorph {
public:
  /// @param source_controls, target_controls  beier_neely: 2S by 2 segments (rows 2k, 2k + 1 are
  ///   the ends of segment k); mls: #P by 2 control points.
  /// @throws InvalidInput for an empty image, controls rejected by LineSegmentWarp or MlsWarp,
  ///   a segment whose interpolated length reaches zero at some t in [0, 1], or a bad grid_step.
  WarpMorph(const RgbaImage& source, const RgbaImage& target, Points2 source_controls,
            Points2 target_controls, WarpMorphOptions options = {});

  /// The controls of the frame at t: (1 - t) * source + t * target.
  Points2 controls_at(double t) const;

  /// Draws the frame at t (clamped to [0, 1]) into `out`, resized to width x height (1..16384).
  void render(double t, int width, int height, RgbaImage& out) const;
  RgbaImage render(double t, int width, int height) const;

  /// One image alone, deformed so that its controls go to `frame` (#controls by 2, in frame
  /// pixels; any positions, not only controls_at(t)), with the same maps as render(): `source`
  /// true deforms the source image, false the target. render(t) blends
  /// render_image(true, controls_at(t)) and render_image(false, controls_at(t)) with weights
  /// 1 - t and t (before rounding).
  /// @throws InvalidInput for a bad size, a wrong row count, or (Beier-Neely) a frame segment of
  ///   zero length.
  void render_image(bool source, const Points2& frame, int width, int height, RgbaImage& out) const;
  RgbaImage render_image(bool source, const Points2& frame, int width, int height) const;

  int source_width() const { return source_.width; }
  int source_height() const { return source_.height; }
  /// MLS: whether both images' node coefficients are stored (false when precompute is off or
  /// they would exceed 2^23 doubles, 64 MiB, per image; they are then recomputed every frame).
  bool mls_precomputed() const {
    return source_grid_.field && source_grid_.field->precomputed() &&
           target_grid_.field->precomputed();
  }

private:
  static void check_size(int width, int height);
  // Image positions (x, y interleaved) of every output pixel for the source or target image
  // deformed onto the frame controls.
  void positions(bool source, const Points2& frame, int width, int height,
                 std::vector<float>& out) const;
  // Samples and blends (1 - tw) source + tw target (either may be absent) into out.
  void compose(const std::vector<float>* to_source, const std::vector<float>* to_target, float tw,
               int width, int height, RgbaImage& out) const;

  PremultipliedTexture source_, target_;
  Points2 source_controls_, target_controls_;
  WarpMorphOptions options_;
  /// MLS: an image's forward grid (nodes row-major, gw x gh, spaced grid_step from origin).
  struct MlsGrid {
    std::shared_ptr<const MlsPrecomputed> field;
    double x0 = 0, y0 = 0;
    int gw = 0, gh = 0;
  };
  MlsGrid source_grid_, target_grid_;
};

}  // namespace morphkit
