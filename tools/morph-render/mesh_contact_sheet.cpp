// SPDX-License-Identifier: GPL-3.0-or-later
#include "tools/morph-render/mesh_contact_sheet.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "formats/colour_legend.h"
#include "formats/contact_sheet.h"
#include "tools/morph-render/format_value.h"
#include "tools/morph-render/sheet_layout.h"

namespace morphkit::tools::morph_render {

RgbaImage mesh_contact_sheet(const Args& a, const Setup& s, const MorphFrames& m) {
  const SheetLayout layout = sheet_layout(a, static_cast<int>(m.frames.size()));
  const int k = static_cast<int>(layout.frames.size());
  RenderOptions cell = s.options;
  cell.width = a.sheet_cell;
  cell.height = std::max(
      1, static_cast<int>(std::lround(1.0 * a.sheet_cell * cell.height / s.options.width)));
  const MorphRenderer renderer(m.triangles, m.source, m.target, m.layers, cell);
  std::vector<RgbaImage> cells;
  std::vector<std::string> captions;
  for (const int i : layout.frames) {
    const MorphFrame& f = m.frames[static_cast<std::size_t>(i)];
    cells.push_back(renderer.render(f.vertices, f.t, f.rotations));
    captions.push_back(format_value("t = %.3g", f.t));
  }
  const int sheet_width = std::min(layout.columns, k) * (a.sheet_cell + 4) + 4;
  RgbaImage sheet = make_contact_sheet(
      cells, captions, layout.columns, cell.opaque ? cell.background : Rgba8{255, 255, 255, 255},
      s.legend_title.empty() ? 0 : colour_legend_height(sheet_width), a.sheet_title);
  s.legend(sheet);
  return sheet;
}

}  // namespace morphkit::tools::morph_render
