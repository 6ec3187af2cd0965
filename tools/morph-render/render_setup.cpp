// SPDX-License-Identifier: GPL-3.0-or-later
#include "tools/morph-render/render_setup.h"

#include <cmath>
#include <utility>
#include <vector>

#include "core/geometry/pi.h"
#include "formats/colour_legend.h"
#include "tools/common/input_context.h"
#include "tools/common/load_texture.h"
#include "tools/common/parse_size.h"
#include "tools/morph-render/format_value.h"

namespace morphkit::tools::morph_render {
namespace {

/// The value range of --color-by over every frame: rotation symmetric about 0, distortion from 1.
void colour_range(Setup& s, const MorphFrames& m, const std::string& name) {
  RenderOptions& o = s.options;
  double lo = o.color_by == ColorBy::distortion ? 1 : HUGE_VAL, hi = -HUGE_VAL;
  for (std::size_t i = 0; i < m.frames.size(); ++i) {
    const Eigen::VectorXd v = with_input_context(name + ": frames[" + std::to_string(i) + "]", [&] {
      return triangle_values(o.color_by, m.source, m.frames[i].vertices, m.triangles,
                             m.frames[i].rotations, m.layers);
    });
    const bool symmetric = o.color_by == ColorBy::rotation;
    for (double x : v) {
      if (std::isnan(x)) continue;
      lo = std::min(lo, symmetric ? -std::abs(x) : x),
      hi = std::max(hi, symmetric ? std::abs(x) : x);
    }
  }
  if (!(lo <= hi)) lo = hi = 0;
  o.value_lo = lo, o.value_hi = hi;
  const bool degrees = o.color_by == ColorBy::rotation;
  s.legend_lo = format_value("%.3g", degrees ? lo * 180 / kPi : lo) + (degrees ? " deg" : "");
  s.legend_hi = format_value("%.3g", degrees ? hi * 180 / kPi : hi) + (degrees ? " deg" : "");
}

}  // namespace

void Setup::legend(RgbaImage& image) const {
  if (options.fill != Fill::color_by || legend_title.empty()) return;
  draw_colour_legend(
      image, options.color_by == ColorBy::rotation ? ColorScale::diverging : ColorScale::sequential,
      legend_lo, legend_hi, legend_title);
}

Setup make_setup(const Args& a, const MorphFrames& m, const std::string& name) {
  Setup s;
  RenderOptions& o = s.options = a.render;
  Texture source = load_texture(a.source_image, a.image_frame, m.source);
  Texture target = load_texture(a.target_image, a.image_frame, m.target);
  if (source.image) o.source_scale_x = source.scale_x(), o.source_scale_y = source.scale_y();
  if (target.image) o.target_scale_x = target.scale_x(), o.target_scale_y = target.scale_y();
  s.source = std::move(source.image), s.target = std::move(target.image);
  o.source_image = s.source.get(), o.target_image = s.target.get();
  o.fill = s.source || s.target ? Fill::texture : a.color_by.empty() ? Fill::flat : Fill::color_by;
  const RgbaImage* first = s.source ? s.source.get() : s.target.get();
  const std::vector<int> frame = !a.image_frame.empty() ? parse_size(a.image_frame)
                                 : first ? std::vector<int>{first->width, first->height}
                                         : std::vector<int>{};
  if (a.view == "image" && frame.empty()) {
    throw CLI::ValidationError("--view", "'image' needs --image-frame or a texture");
  }
  const std::vector<int> size = !a.size.empty()     ? parse_size(a.size)
                                : a.view == "image" ? frame
                                                    : std::vector<int>{512, 512};
  o.width = size[0], o.height = size[1];
  if (a.view == "image") o.view = {-0.5, -0.5, frame[0] - 0.5, frame[1] - 0.5};
  if (a.view.empty()) {
    std::vector<const Points2*> all;
    for (const MorphFrame& f : m.frames) all.push_back(&f.vertices);
    o.view = fit_view_box(all, o.width, o.height, a.margin);
  }
  if (o.fill == Fill::color_by) {
    o.color_by = a.color_by == "rotation"     ? ColorBy::rotation
                 : a.color_by == "distortion" ? ColorBy::distortion
                 : a.color_by == "part"       ? ColorBy::part
                                              : ColorBy::depth;
    colour_range(s, m, name);
    // Parts are categories: their colours are listed in docs/man/morph-render.md, not on a bar.
    if (!a.no_legend && o.color_by != ColorBy::part) {
      s.legend_title = o.color_by == ColorBy::distortion ? "distortion sigma1/sigma2" : a.color_by;
    }
  }
  return s;
}

}  // namespace morphkit::tools::morph_render
