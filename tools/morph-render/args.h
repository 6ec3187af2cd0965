// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// morph-render's command line (docs/man/morph-render.md), apart from main.cpp so that tests can
/// parse argument lists without running the tool.
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "core/render/morph_renderer.h"
#include "core/warp/warp_morph.h"

namespace morphkit::tools::morph_render {

struct Args {
  std::string frames = "-";  ///< FRAMES: morph-frames JSON, "-" is stdin
  std::string output;        ///< -o: PNG pattern with %04d; "" writes none
  std::string sheet;         ///< --sheet: contact sheet PNG; "" writes none
  int sheet_frames = 9;      ///< --sheet-frames: K frames picked evenly
  int sheet_columns = 0;     ///< --sheet-columns: 0 = ceil(sqrt(K))
  int sheet_cell = 256;      ///< --sheet-cell: cell width in pixels
  std::string sheet_title;   ///< --sheet-title: one line above the sheet's cells; "" none
  std::string video;         ///< --video: .gif (built in) or .mp4/... (ffmpeg)
  double fps = 12;           ///< --fps
  std::string source_image;  ///< --source-image: texture of the source mesh
  std::string target_image;  ///< --target-image: texture of the target mesh
  std::string image_frame;   ///< --image-frame WxH: the mesh's pixel frame; "" = each image's size
  std::string color_by;      ///< --color-by rotation|distortion|depth|part; "" = none
  std::string color;         ///< --color: flat fill colour
  std::string background;    ///< --background COLOR; "" = transparent
  bool no_legend = false;    ///< --no-legend
  std::string size;          ///< --size WxH; "" = 512x512, or the image frame with --view image
  std::string view;          ///< --view x0,y0,x1,y1 or "image"; "" = fit
  double margin = 0.05;      ///< --margin for the fitted view
  RenderOptions render;      ///< --wireframe, --wire-width, --y-up
  int threads = 2;           ///< -j, --threads
  int png_level = 1;         ///< --png-level: zlib level 0..9
  int verbosity = 0;
  std::string warp;      ///< --warp beier-neely|mls-affine|mls-similar|mls-rigid; "" = mesh
  std::string lines;     ///< --lines: segment pairs JSON (beier-neely)
  std::string points;    ///< --points: control point pairs JSON (mls-*)
  int warp_frames = 30;  ///< --frames N (with --warp): t = i / (N - 1)
  WarpMorphOptions warp_options;  ///< --line-a/-b/-p, --mls-alpha, --grid-step
};

/// "#rrggbb", "#rrggbbaa", "R,G,B" (0..255) or white, black, grey, gray.
/// @throws CLI::ValidationError (exit code 2) otherwise.
Rgba8 parse_color(const std::string& text);

/// Adds the options of the command line to `app`, bound to the fields of `a`; the final
/// callback checks the combinations and throws CLI::ValidationError (exit code 2).
void add_args(CLI::App& app, Args& a);

}  // namespace morphkit::tools::morph_render
