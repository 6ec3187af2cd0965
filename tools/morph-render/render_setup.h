// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// morph-render: from the parsed command line and the frames to the renderer's options (textures,
/// picture size, view box, colour scale and its legend).
#include <memory>
#include <string>

#include "core/render/morph_renderer.h"
#include "formats/json_morph_frames.h"
#include "tools/morph-render/args.h"

namespace morphkit::tools::morph_render {

/// What the mesh path renders with: the options and the textures and legend they refer to.
struct Setup {
  std::unique_ptr<RgbaImage> source, target;  ///< textures (null when not given)
  RenderOptions options;                      ///< refers to source and target
  std::string legend_lo, legend_hi, legend_title;
  /// Draws the colour bar of --color-by (unless --no-legend) onto `image`.
  void legend(RgbaImage& image) const;
};

/// The options of --color-by, --size, --view, the textures and the legend, for the frames `m`
/// read from `name`.
/// @throws FormatError, InvalidInput for bad textures or frames; CLI::ValidationError (usage)
///   for --view image without an image frame.
Setup make_setup(const Args& a, const MorphFrames& m, const std::string& name);

}  // namespace morphkit::tools::morph_render
