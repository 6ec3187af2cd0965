// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The colour scales of morph-render's --color-by pictures and their legends.
#include "core/render/rgba_image.h"

namespace morphkit {

enum class ColorScale {
  diverging,    ///< s in [-1, 1]: blue (-1), light grey (0), red (+1), as thesis Fig. 4.5 (which
                ///< has white at 0, invisible on a white sheet)
  sequential,   ///< s in [0, 1]: dark blue, teal, green, yellow (viridis-like), as Fig. 4.6
  categorical,  ///< s = a category index 0, 1, 2...: 10 distinct colours (Tableau 10), repeating
};

/// The opaque colour of value s on `scale`; s outside the range is clamped, NaN is mid-grey.
Rgba8 colormap(ColorScale scale, double s);

}  // namespace morphkit
