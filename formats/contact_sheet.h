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
/// `footer` blank rows are added at the bottom (room for a legend). A non-empty `title` is one
/// line of text on a strip of contact_sheet_title_height(cell height) rows added at the top,
/// left-aligned, in the same font and colour (scaled down to fit the sheet's width if needed).
/// @throws InvalidInput for no cell, cells of different sizes, captions not one per cell,
///   columns < 1 or a title with a line break.
RgbaImage make_contact_sheet(const std::vector<RgbaImage>& cells,
                             const std::vector<std::string>& captions, int columns,
                             Rgba8 background = {255, 255, 255, 255}, int footer = 0,
                             const std::string& title = "");

/// Rows of the title strip of a sheet whose cells are `cell_height` pixels high (0 without title).
int contact_sheet_title_height(int cell_height);

}  // namespace morphkit
