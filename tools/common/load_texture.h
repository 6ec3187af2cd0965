// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// A texture of --source-image / --target-image, scaled onto the mesh's pixel frame
/// (--image-frame): shared by morph-render, which draws it, and arap-interp, which embeds it.
#include <memory>
#include <string>

#include "core/geometry/polygon.h"
#include "core/render/rgba_image.h"

namespace morphkit::tools {

/// A texture image and the pixel frame of the mesh it is mapped onto.
struct Texture {
  std::unique_ptr<RgbaImage> image;       ///< null when no file was given
  int frame_width = 0, frame_height = 0;  ///< the mesh's pixel frame, in mesh units
  /// Image pixels per mesh unit (RenderOptions::source_scale_x, ...).
  double scale_x() const;
  double scale_y() const;
};

/// Reads the texture `path` ("" gives an empty Texture) for the mesh `mesh` (#V by 2) in the
/// pixel frame `frame` ("WxH"; "" = the image's own size).
/// @throws FormatError naming the file if it cannot be read or misses a vertex of `mesh`
///   (first_vertex_outside_image()); CLI::ValidationError for a bad `frame`.
Texture load_texture(const std::string& path, const std::string& frame, const Points2& mesh);

}  // namespace morphkit::tools
