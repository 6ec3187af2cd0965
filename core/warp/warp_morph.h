// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Image morphing by warping (thesis 4.1.1-4.1.2): line segments or moving least squares.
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
  /// Both backward maps are evaluated exactly on the nodes of a grid every `grid_step` output
  /// pixels (and on the last row and column) and interpolated bilinearly in between; 1 evaluates
  /// every pixel exactly. 1..64, default 8.
  int grid_step = 8;
  bool opaque = false;                   ///< true: composite over `background`. Default off.
  Rgba8 background{255, 255, 255, 255};  ///< Default white.
};

/// Morphs a source image into a target image. The frame at t has the controls
/// (1 - t) * source + t * target; each output pixel is mapped backwards by the warp from the frame
/// controls to the source controls and by the one to the target controls, both images are sampled
/// there bilinearly (premultiplied alpha, clamped to the border) and blended (1 - t) * source +
/// t * target, so t = 0 shows the source image and t = 1 the target.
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

  int source_width() const { return source_.width; }
  int source_height() const { return source_.height; }

private:
  PremultipliedTexture source_, target_;
  Points2 source_controls_, target_controls_;
  WarpMorphOptions options_;
};

}  // namespace morphkit
