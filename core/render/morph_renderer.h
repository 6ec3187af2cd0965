// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Draws frames of a morph: textured (thesis 4.1.3, eq. 4.11), flat, or coloured per triangle.
#include <Eigen/Core>
#include <utility>
#include <vector>

#include "core/geometry/polygon.h"
#include "core/geometry/triangle_layers.h"
#include "core/render/colormap.h"
#include "core/render/coverage_canvas.h"
#include "core/render/premultiplied_texture.h"
#include "core/render/rgba_image.h"
#include "core/render/triangle_values.h"
#include "core/render/view_box.h"

namespace morphkit {

enum class Fill { texture, flat, color_by };

/// How MorphRenderer draws. Defaults give a flat grey shape on a transparent background.
struct RenderOptions {
  int width = 512, height = 512;  ///< picture size in pixels (1..16384). Default 512 x 512.
  ViewBox view;                   ///< the part of the mesh plane shown (see ViewBox)
  bool y_up = false;  ///< false (default): mesh y grows downwards, the image frame of silhouettes
  Fill fill = Fill::flat;                ///< what fills the triangles. Default flat.
  Rgba8 color{170, 178, 190, 255};       ///< Fill::flat colour. Default light blue-grey.
  ColorBy color_by = ColorBy::rotation;  ///< Fill::color_by: the per-triangle value shown
  /// Fill::color_by: the values mapped to the ends of the scale. Rotation uses the diverging
  /// scale with 0 white and |value| = value_hi full colour; the others the sequential scale from
  /// value_lo to value_hi. Default [0, 1].
  double value_lo = 0, value_hi = 1;
  /// Fill::texture: the source and target images (either may be null: the other one is then
  /// used at every t, following its own mesh). Pixel centre (i, j) of an image is at mesh point
  /// ((i + 0.5) / scale_x - 0.5, (j + 0.5) / scale_y - 0.5): with scale 1 (default) the
  /// silhouette convention, the centre of pixel (c, r) at mesh point (c, r), y down.
  const RgbaImage* source_image = nullptr;
  const RgbaImage* target_image = nullptr;
  double source_scale_x = 1, source_scale_y = 1;  ///< source image pixels per mesh unit
  double target_scale_x = 1, target_scale_y = 1;  ///< target image pixels per mesh unit
  bool wireframe = false;             ///< draw every edge once over the fill. Default off.
  Rgba8 wire_color{40, 40, 40, 255};  ///< Default dark grey.
  double wire_width = 1.0;            ///< in pixels (0.25..16). Default 1.
  bool opaque = false;  ///< true: composite over `background`; false (default): transparent
  Rgba8 background{255, 255, 255, 255};
};

/// Renders frames of one morph. Triangles are drawn near to far on a 4 x 4 supersampled coverage
/// grid (CoverageCanvas): larger `depth` in front, ties (and no depth) broken by a later index in
/// front, so that a self-overlapping frame shows its nearest layer; adjacent triangles share edge
/// pixels without cracks or double blending, boundary pixels are anti-aliased.
///
/// Texture fill: a pixel centre p of a frame triangle gets its barycentric coordinates, which give
/// the corresponding points in the source and target triangles; the bilinear samples there are
/// blended (1 - t) * source + t * target (premultiplied alpha), so t = 0 shows the source image and
/// t = 1 the target. (Thesis eq. 4.11 names the weights the other way round.) Samples outside an
/// image are clamped to its border.
///
/// Thread safety: render() is const and may run concurrently with distinct canvases.
class MorphRenderer {
public:
  /// @param F  #F by 3 triangles.  @param source, target  #V by 2 end meshes (mesh units).
  /// @param layers  optional #F per-triangle depth (larger in front) and parts (ColorBy::part).
  /// @throws InvalidInput for mismatched sizes, indices out of range, bad options, a missing
  ///   image for Fill::texture, or an image that does not cover its mesh (a vertex maps outside
  ///   the image's pixel centres by more than half a pixel).
  MorphRenderer(Triangles F, Points2 source, Points2 target, TriangleLayers layers,
                const RenderOptions& options);

  /// Draws one frame at time t (texture weight) with #V by 2 vertices `frame` and #F `rotations`
  /// (needed for ColorBy::rotation only) into `out` (resized). `canvas` is scratch memory of the
  /// options' size, reused between calls to avoid allocations.
  /// @throws InvalidInput for a frame of the wrong size or missing rotations.
  void render(const Points2& frame, double t, const Eigen::VectorXd& rotations, RgbaImage& out,
              CoverageCanvas& canvas) const;
  RgbaImage render(const Points2& frame, double t, const Eigen::VectorXd& rotations = {}) const;

  const RenderOptions& options() const { return options_; }

private:
  struct Texture : PremultipliedTexture {
    double scale_x = 1, scale_y = 1;  // image pixels per mesh unit
  };
  static Texture premultiply(const RgbaImage& image, double sx, double sy);
  void check_cover(const Texture& tex, const Points2& mesh, const char* which) const;

  Triangles F_;
  Points2 source_, target_;
  TriangleLayers layers_;
  RenderOptions options_;
  std::vector<int> order_;                  // near to far
  std::vector<std::pair<int, int>> edges_;  // each edge once, sorted
  Texture source_texture_, target_texture_;
};

}  // namespace morphkit
