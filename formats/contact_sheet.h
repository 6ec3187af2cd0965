// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// A contact sheet: rendered frames in a grid, each with a caption line below it.
#include <string>
#include <vector>

#include "core/render/rgba_image.h"

namespace morphkit {

/// Lays `cells` (all the same size) out row by row, `columns` per row, each with its caption
/// (e.g. "t = 0.25") centred on a strip below it, over an opaque `background`; transparent
/// cell pixels show the background. Captions are drawn with OpenCV's Hershey font, dark grey.
/// `footer` blank rows are added at the bottom (room for a legend).
/// @throws InvalidInput for no cell, cells of different sizes, captions not one per cell, or
///   columns < 1.
RgbaImage make_contact_sheet(const std::vector<RgbaImage>& cells,
                             const std::vector<std::string>& captions, int columns,
                             Rgba8 background = {255, 255, 255, 255}, int footer = 0);

}  // namespace morphkit
