// SPDX-License-Identifier: GPL-3.0-or-later
#include "tools/morph-render/args.h"

#include <cstdint>
#include <cstdio>
#include <map>

#include "tools/common/add_texture_options.h"
#include "tools/common/input_file.h"
#include "tools/common/output_file.h"
#include "tools/common/parse_size.h"
#include "tools/common/require_one_dash.h"
#include "tools/common/verbosity_flag.h"

namespace morphkit::tools::morph_render {

Rgba8 parse_color(const std::string& text) {
  static const std::map<std::string, Rgba8> named = {{"white", {255, 255, 255, 255}},
                                                     {"black", {0, 0, 0, 255}},
                                                     {"grey", {128, 128, 128, 255}},
                                                     {"gray", {128, 128, 128, 255}}};
  if (named.count(text)) return named.at(text);
  unsigned v[4] = {0, 0, 0, 255};
  char rest = 0;
  const bool hex6 = text.size() == 7 &&
                    std::sscanf(text.c_str(), "#%2x%2x%2x%c", &v[0], &v[1], &v[2], &rest) == 3;
  const bool hex8 = text.size() == 9 && std::sscanf(text.c_str(), "#%2x%2x%2x%2x%c", &v[0], &v[1],
                                                    &v[2], &v[3], &rest) == 4;
  const bool rgb = std::sscanf(text.c_str(), "%u,%u,%u%c", &v[0], &v[1], &v[2], &rest) == 3 &&
                   text.find_first_not_of("0123456789,") == std::string::npos;
  if (!(hex6 || hex8 || rgb) || v[0] > 255 || v[1] > 255 || v[2] > 255) {
    throw CLI::ValidationError(text,
                               "expected a colour: #rrggbb, #rrggbbaa, R,G,B or a name "
                               "(white, black, grey)");
  }
  return {static_cast<std::uint8_t>(v[0]), static_cast<std::uint8_t>(v[1]),
          static_cast<std::uint8_t>(v[2]), static_cast<std::uint8_t>(v[3])};
}

void add_args(CLI::App& app, Args& a) {
  const auto size_check =
      CLI::Validator([](std::string& s) { return parse_size(s), std::string(); }, "");
  const auto colour_check =
      CLI::Validator([](std::string& s) { return parse_color(s), std::string(); }, "");
  app.add_option("FRAMES", a.frames, "Morph-frames JSON (- is stdin)")
      ->type_name("FILE")
      ->capture_default_str()
      ->check(input_file());
  app.add_option("-o,--output", a.output, "PNG frames, a pattern with a frame number: f_%04d.png")
      ->type_name("PATTERN");
  app.add_option("--sheet", a.sheet, "Contact sheet PNG of --sheet-frames frames with t labels")
      ->type_name("FILE.png")
      ->check(output_file());
  app.add_option("--sheet-frames", a.sheet_frames, "Frames on the sheet, picked evenly")
      ->type_name("K")
      ->capture_default_str()
      ->check(CLI::Range(1, 100));
  app.add_option("--sheet-columns", a.sheet_columns, "Columns of the sheet (default ceil(sqrt K))")
      ->type_name("C")
      ->check(CLI::Range(1, 100));
  app.add_option("--sheet-cell", a.sheet_cell, "Width of a sheet cell in pixels")
      ->type_name("PIXELS")
      ->capture_default_str()
      ->check(CLI::Range(32, 4096));
  app.add_option("--sheet-title", a.sheet_title, "One line of text above the sheet's cells")
      ->type_name("TEXT")
      ->check([](const std::string& t) {
        return t.find_first_of("\r\n") == std::string::npos ? std::string()
                                                            : std::string("must be one line");
      });
  app.add_option("--video", a.video, "Video of all frames: .gif, or .mp4/.mkv/.avi with ffmpeg")
      ->type_name("FILE")
      ->check(output_file());
  app.add_option("--fps", a.fps, "Video frame rate")
      ->capture_default_str()
      ->check(CLI::Range(1.0, 120.0));
  add_texture_options(app, a.source_image, a.target_image, a.image_frame);
  app.add_option("--color-by", a.color_by,
                 "Colour triangles by rotation, distortion, depth or (body) part")
      ->check(CLI::IsMember({"rotation", "distortion", "depth", "part"}))
      ->type_name("WHAT");
  app.add_option("--color", a.color, "Flat fill colour")->check(colour_check)->type_name("COLOR");
  app.add_option("--background", a.background, "Opaque background (default transparent)")
      ->check(colour_check)
      ->type_name("COLOR");
  app.add_flag("--no-legend", a.no_legend, "No colour bar with --color-by");
  app.add_flag("--wireframe", a.render.wireframe, "Draw the triangle edges");
  app.add_option("--wire-width", a.render.wire_width, "Edge width in pixels")
      ->capture_default_str()
      ->check(CLI::Range(0.25, 16.0));
  app.add_flag("--y-up", a.render.y_up, "Mesh y grows upwards (default: down, the image frame)");
  app.add_option("--size", a.size, "Frame size in pixels (default 512x512)")
      ->type_name("WxH")
      ->check(size_check);
  auto* view = app.add_option("--view", a.view,
                              "Shown box x0,y0,x1,y1 in mesh units, or 'image' (the image frame)")
                   ->type_name("BOX|image");
  app.add_flag("--fit", "One box holding every frame, with --margin (the default)")->excludes(view);
  app.add_option("--margin", a.margin, "Margin of --fit, a fraction of the box on each side")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1.0));
  app.add_option("-j,--threads", a.threads, "Frames rendered in parallel")
      ->capture_default_str()
      ->check(CLI::Range(1, 64));
  app.add_option("--png-level", a.png_level, "PNG compression level 0..9 (same pixels)")
      ->capture_default_str()
      ->check(CLI::Range(0, 9));
  add_verbosity_flag(app, a.verbosity);
  app.add_option("--warp", a.warp, "Image-space morph without a mesh: line segments or MLS")
      ->check(CLI::IsMember({"beier-neely", "mls-affine", "mls-similar", "mls-rigid"}))
      ->type_name("METHOD");
  app.add_option("--lines", a.lines, "Segment pairs of --warp beier-neely (JSON)")
      ->type_name("FILE")
      ->check(input_file());
  app.add_option("--points", a.points, "Control point pairs of --warp mls-* (JSON)")
      ->type_name("FILE")
      ->check(input_file());
  app.add_option("--frames", a.warp_frames, "Frames of --warp, t = 0 .. 1 evenly")
      ->type_name("N")
      ->capture_default_str()
      ->check(CLI::Range(1, 100000));
  app.add_option("--line-a", a.warp_options.lines.a, "Beier-Neely a (pixels, > 0)")
      ->capture_default_str()
      ->check(CLI::Range(1e-6, 1e6));
  app.add_option("--line-b", a.warp_options.lines.b, "Beier-Neely b (distance fall-off)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 16.0));
  app.add_option("--line-p", a.warp_options.lines.p, "Beier-Neely p (weight of long lines)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 4.0));
  app.add_option("--mls-alpha", a.warp_options.mls.alpha, "MLS weight exponent alpha")
      ->capture_default_str()
      ->check(CLI::Range(0.1, 8.0));
  app.add_option("--grid-step", a.warp_options.grid_step,
                 "Warp evaluated every N pixels, bilinear between (1 = every pixel)")
      ->capture_default_str()
      ->check(CLI::Range(1, 64));
  app.callback([&a, &app] {
    if (!a.warp.empty()) {
      const bool lines = a.warp == "beier-neely";
      if (app.count("FRAMES")) throw CLI::ValidationError("FRAMES", "not with --warp");
      if (a.source_image.empty() || a.target_image.empty()) {
        throw CLI::ValidationError("--warp", "needs --source-image and --target-image");
      }
      if (lines ? a.lines.empty() : a.points.empty()) {
        throw CLI::ValidationError("--warp", std::string("--warp ") + a.warp + " needs " +
                                                 (lines ? "--lines" : "--points"));
      }
      if (!(lines ? a.points : a.lines).empty()) {
        throw CLI::ValidationError(lines ? "--points" : "--lines", "not with --warp " + a.warp);
      }
      if (!a.view.empty() || !a.color_by.empty() || !a.image_frame.empty() || a.render.wireframe) {
        throw CLI::ValidationError("--warp",
                                   "not with --view, --color-by, --image-frame or --wireframe");
      }
      a.warp_options.method = lines ? WarpMethod::beier_neely : WarpMethod::mls;
      a.warp_options.mls.variant = a.warp == "mls-affine"    ? MlsVariant::affine
                                   : a.warp == "mls-similar" ? MlsVariant::similarity
                                                             : MlsVariant::rigid;
    } else if (!a.lines.empty() || !a.points.empty() || app.count("--frames")) {
      throw CLI::ValidationError("--lines, --points, --frames", "only with --warp");
    }
    if (a.output.empty() && a.sheet.empty() && a.video.empty()) {
      throw CLI::ValidationError("-o, --sheet, --video", "give at least one output");
    }
    if (a.output == "-") throw CLI::ValidationError("-o", "frames cannot go to stdout");
    require_one_dash(
        Dash::stdin_input, "FRAMES, --source-image, --target-image, --lines, --points",
        {a.warp.empty() ? a.frames : "", a.source_image, a.target_image, a.lines, a.points});
    require_one_dash(Dash::stdout_output, "--sheet, --video", {a.sheet, a.video});
    if (!a.color_by.empty() && !(a.source_image.empty() && a.target_image.empty())) {
      throw CLI::ValidationError("--color-by", "not with --source-image/--target-image");
    }
    if (!a.view.empty() && a.view != "image") {
      double b[4];
      char rest = 0;
      if (std::sscanf(a.view.c_str(), "%lf,%lf,%lf,%lf%c", &b[0], &b[1], &b[2], &b[3], &rest) !=
              4 ||
          !(b[2] > b[0] && b[3] > b[1])) {
        throw CLI::ValidationError("--view",
                                   "expected x0,y0,x1,y1 with x0 < x1, y0 < y1, or image");
      }
      a.render.view = {b[0], b[1], b[2], b[3]};
    }
    if (!a.color.empty()) a.render.color = parse_color(a.color);
    if (!a.background.empty())
      a.render.opaque = true, a.render.background = parse_color(a.background);
  });
}

}  // namespace morphkit::tools::morph_render
