// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// morph-render --warp: the two images and their controls to the same frame sequences, contact
/// sheets and videos as the mesh path (docs/man/morph-render.md, WARPS). Header-only: the tool
/// builds one translation unit, main.cpp.
#include <memory>
#include <string>
#include <vector>

#include "core/render/parallel_frames.h"
#include "core/warp/warp_morph.h"
#include "formats/contact_sheet.h"
#include "formats/frame_sequence.h"
#include "formats/json_warp_controls.h"
#include "formats/png_image.h"
#include "formats/video_writer.h"
#include "tools/common/input_context.h"
#include "tools/common/log.h"
#include "tools/common/progress_bar.h"
#include "tools/morph-render/render_setup.h"

namespace morphkit::tools::morph_render {

inline int run_warp(const Args& a, const Log& log) {
  const bool lines = a.warp == "beier-neely";
  const std::string& file = lines ? a.lines : a.points;
  const WarpControls c =
      read_warp_controls(file, lines ? WarpControlKind::lines : WarpControlKind::points);
  const RgbaImage source = read_rgba_image(a.source_image);
  const RgbaImage target = read_rgba_image(a.target_image);
  WarpMorphOptions o = a.warp_options;
  o.opaque = a.render.opaque, o.background = a.render.background;
  const WarpMorph morph =
      with_input_context(file, [&] { return WarpMorph(source, target, c.source, c.target, o); });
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
    const int k = std::min(a.sheet_frames, n);
    const int cell_h =
        std::max(1, static_cast<int>(std::lround(1.0 * a.sheet_cell * size[1] / size[0])));
    std::vector<RgbaImage> cells;
    std::vector<std::string> captions;
    for (int j = 0; j < k; ++j) {
      const int i = k == 1 ? 0 : static_cast<int>(std::lround(j * (n - 1.0) / (k - 1)));
      cells.push_back(morph.render(time(i), a.sheet_cell, cell_h));
      captions.push_back(format("t = %.3g", time(i)));
    }
    const int columns =
        a.sheet_columns ? a.sheet_columns : static_cast<int>(std::ceil(std::sqrt(k)));
    write_png(a.sheet,
              make_contact_sheet(cells, captions, columns,
                                 o.opaque ? o.background : Rgba8{255, 255, 255, 255}, 0,
                                 a.sheet_title),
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
