// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The colour bar drawn on --color-by pictures (thesis Fig. 4.5-4.6).
#include <string>

#include "core/render/colormap.h"
#include "core/render/rgba_image.h"

namespace morphkit {

/// The height in pixels of the legend draw_colour_legend() puts on a picture `width` pixels wide.
int colour_legend_height(int width);

/// Draws, in the bottom-left corner of `image`, a horizontal bar of `scale` from value `lo`
/// (left) to `hi` (right) on a white box, the two values printed at its ends and `title` above
/// it. The bar is about a third of the picture wide; pictures under 64 pixels get no legend.
void draw_colour_legend(RgbaImage& image, ColorScale scale, const std::string& lo,
                        const std::string& hi, const std::string& title);

}  // namespace morphkit
