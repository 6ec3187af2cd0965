// SPDX-License-Identifier: GPL-3.0-or-later
#include "tools/common/load_texture.h"

#include <sstream>

#include "core/render/image_covers_mesh.h"
#include "formats/format_error.h"
#include "formats/input_name.h"
#include "formats/png_image.h"
#include "tools/common/parse_size.h"

namespace morphkit::tools {

double Texture::scale_x() const { return static_cast<double>(image->width) / frame_width; }
double Texture::scale_y() const { return static_cast<double>(image->height) / frame_height; }

Texture load_texture(const std::string& path, const std::string& frame, const Points2& mesh) {
  Texture t;
  if (path.empty()) return t;
  t.image = std::make_unique<RgbaImage>(read_rgba_image(path));
  const std::vector<int> f =
      frame.empty() ? std::vector<int>{t.image->width, t.image->height} : parse_size(frame);
  t.frame_width = f[0], t.frame_height = f[1];
  const int i =
      first_vertex_outside_image(mesh, t.image->width, t.image->height, t.scale_x(), t.scale_y());
  if (i >= 0) {
    std::ostringstream m;
    m << t.image->width << "x" << t.image->height << " image does not cover the mesh: vertex " << i
      << " at (" << mesh(i, 0) << ", " << mesh(i, 1)
      << ") is outside it (hint: --image-frame WxH scales an image onto the silhouette's frame)";
    throw FormatError(input_name(path), m.str());
  }
  return t;
}

}  // namespace morphkit::tools
