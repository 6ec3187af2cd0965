// SPDX-License-Identifier: GPL-3.0-or-later
// morph-render: textured morph frames to PNG sequences, contact sheets and video
// (docs/man/morph-render.md).
#include <algorithm>
#include <chrono>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "core/render/coverage_canvas.h"
#include "core/render/parallel_frames.h"
#include "formats/format_error.h"
#include "formats/frame_sequence.h"
#include "formats/input_name.h"
#include "formats/json_morph_frames.h"
#include "formats/png_image.h"
#include "formats/read_text_file.h"
#include "formats/video_writer.h"
#include "tools/common/input_context.h"
#include "tools/common/log.h"
#include "tools/common/progress_bar.h"
#include "tools/common/run_tool.h"
#include "tools/morph-render/args.h"
#include "tools/morph-render/format_value.h"
#include "tools/morph-render/mesh_contact_sheet.h"
#include "tools/morph-render/render_setup.h"
#include "tools/morph-render/warp_run.h"

namespace morphkit::tools::morph_render {
namespace {

constexpr const char* kTool = "morph-render";

int run(const Args& a) {
  const Log log(kTool, a.verbosity);
  if (!a.warp.empty()) return run_warp(a, log);
  const std::string name = input_name(a.frames);
  std::istringstream text(read_text_file(a.frames, kMaxMorphFramesJsonBytes));
  const MorphFrames m = read_morph_frames_json(text, name);
  if (m.frames.empty()) throw FormatError(name, "frames: no frame to render");
  const int n = static_cast<int>(m.frames.size());
  std::unique_ptr<FrameSequenceWriter> sequence;
  if (!a.output.empty()) sequence = std::make_unique<FrameSequenceWriter>(a.output, n);
  if (!a.video.empty()) check_video_container(a.video);
  const Setup s = make_setup(a, m, name);
  const RenderOptions& o = s.options;
  const MorphRenderer renderer = with_input_context(
      name, [&] { return MorphRenderer(m.triangles, m.source, m.target, m.layers, o); });

  std::vector<RgbaImage> video(a.video.empty() ? 0 : m.frames.size());
  std::vector<std::unique_ptr<CoverageCanvas>> canvases(static_cast<std::size_t>(a.threads));
  std::vector<RgbaImage> images(static_cast<std::size_t>(a.threads));  // reused: no page faults
  const auto start = std::chrono::steady_clock::now();
  if (sequence || !video.empty()) {
    ProgressBar bar(log, "rendering");
    parallel_frames(
        n, a.threads,
        [&](int i, int worker) {
          auto& canvas = canvases[static_cast<std::size_t>(worker)];
          if (!canvas) canvas = std::make_unique<CoverageCanvas>(o.width, o.height);
          const MorphFrame& f = m.frames[static_cast<std::size_t>(i)];
          RgbaImage& image = images[static_cast<std::size_t>(worker)];
          renderer.render(f.vertices, f.t, f.rotations, image, *canvas);
          s.legend(image);
          if (sequence) sequence->write(i, encode_png(image, a.png_level));
          if (!video.empty()) video[static_cast<std::size_t>(i)] = image;
        },
        bar.callback());
  }
  const std::chrono::duration<double> seconds = std::chrono::steady_clock::now() - start;
  log.detail("rendered " + std::to_string(n) + " frames of " + std::to_string(o.width) + "x" +
             std::to_string(o.height) + " in " + format_value("%.3f", seconds.count()) + " s (" +
             format_value("%.1f", n / std::max(seconds.count(), 1e-9)) + " frames/s, " +
             std::to_string(a.threads) + " threads" + (sequence ? ", PNG encoded)" : ")"));
  // Frames go last, all at once: a failure before leaves no sequence that looks complete.
  if (!a.sheet.empty()) write_png(a.sheet, mesh_contact_sheet(a, s, m), a.png_level);
  if (!video.empty()) {
    write_video(a.video, video, a.fps, o.opaque ? o.background : Rgba8{255, 255, 255, 255});
  }
  if (sequence) sequence->commit();
  log.info("wrote " + std::to_string(n) + " frames" + (sequence ? " to " + a.output : ""));
  return 0;
}

}  // namespace
}  // namespace morphkit::tools::morph_render

int main(int argc, char** argv) {
  using namespace morphkit::tools::morph_render;
  Args args;
  return morphkit::tools::run_tool(
      kTool, "Renders morph frames as PNG sequences, contact sheets and videos", argc, argv,
      [&](CLI::App& app) { add_args(app, args); }, [&] { return run(args); });
}
