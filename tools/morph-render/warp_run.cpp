// SPDX-License-Identifier: GPL-3.0-or-later
#include "tools/morph-render/warp_run.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "core/render/parallel_frames.h"
#include "core/warp/warp_morph.h"
#include "formats/contact_sheet.h"
#include "formats/frame_sequence.h"
#include "formats/input_name.h"
#include "formats/json_warp_controls.h"
#include "formats/png_image.h"
#include "formats/video_writer.h"
#include "tools/common/input_context.h"
#include "tools/common/parse_size.h"
#include "tools/common/progress_bar.h"
#include "tools/morph-render/format_value.h"
#include "tools/morph-render/sheet_layout.h"

namespace morphkit::tools::morph_render {

int run_warp(const Args& a, const Log& log) {
  const bool lines = a.warp == "beier-neely";
  const std::string& file = lines ? a.lines : a.points;
  const WarpControls c =
      read_warp_controls(file, lines ? WarpControlKind::lines : WarpControlKind::points);
  const RgbaImage source = read_rgba_image(a.source_image);
  const RgbaImage target = read_rgba_image(a.target_image);
  WarpMorphOptions o = a.warp_options;
  o.opaque = a.render.opaque, o.background = a.render.background;
  const WarpMorph morph = with_input_context(
      input_name(file), [&] { return WarpMorph(source, target, c.source, c.target, o); });
  const int n = a.warp_frames;
  const auto time = [n](int i) { return n == 1 ? 0.0 : static_cast<double>(i) / (n - 1); };
  const std::vector<int> size =
      a.size.empty() ? std::vector<int>{source.width, source.height} : parse_size(a.size);
  std::unique_ptr<FrameSequenceWriter> sequence;
  if (!a.output.empty()) sequence = std::make_unique<FrameSequenceWriter>(a.output, n);
  if (!a.video.empty()) check_video_container(a.video);
  std::vector<RgbaImage> video(a.video.empty() ? 0 : static_cast<std::size_t>(n));
  std::vector<RgbaImage> images(static_cast<std::size_t>(a.threads));
  if (sequence || !video.empty()) {
    ProgressBar bar(log, "warping");
    parallel_frames(
        n, a.threads,
        [&](int i, int worker) {
          RgbaImage& image = images[static_cast<std::size_t>(worker)];
          morph.render(time(i), size[0], size[1], image);
          if (sequence) sequence->write(i, encode_png(image, a.png_level));
          if (!video.empty()) video[static_cast<std::size_t>(i)] = image;
        },
        bar.callback());
  }
  if (!a.sheet.empty()) {
    const SheetLayout layout = sheet_layout(a, n);
    const int cell_h =
        std::max(1, static_cast<int>(std::lround(1.0 * a.sheet_cell * size[1] / size[0])));
    std::vector<RgbaImage> cells;
    std::vector<std::string> captions;
    for (const int i : layout.frames) {
      cells.push_back(morph.render(time(i), a.sheet_cell, cell_h));
      captions.push_back(format_value("t = %.3g", time(i)));
    }
    write_png(
        a.sheet,
        make_contact_sheet(cells, captions, layout.columns,
                           o.opaque ? o.background : Rgba8{255, 255, 255, 255}, 0, a.sheet_title),
        a.png_level);
  }
  if (!video.empty()) {
    write_video(a.video, video, a.fps, o.opaque ? o.background : Rgba8{255, 255, 255, 255});
  }
  if (sequence) sequence->commit();
  log.info("wrote " + std::to_string(n) + " warped frames" + (sequence ? " to " + a.output : ""));
  return 0;
}

}  // namespace morphkit::tools::morph_render
