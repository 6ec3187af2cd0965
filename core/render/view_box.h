// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The part of the mesh plane a rendered frame shows, and how it maps to pixels.
#include <vector>

#include "core/geometry/polygon.h"

namespace morphkit {

/// An axis-aligned box of the mesh plane, in mesh units: x0 < x1, y0 < y1.
/// It maps onto a width by height picture so that (x0, y0) is the outer corner of pixel (0, 0)
/// and (x1, y1) that of pixel (width - 1, height - 1): pixel (c, r) has its centre at
/// x = x0 + (c + 0.5) (x1 - x0) / width and, with y down (image frame, as silhouette meshes are),
/// y = y0 + (r + 0.5) (y1 - y0) / height; with y up, y = y1 - (r + 0.5) (y1 - y0) / height.
/// For a silhouette of W by H pixels, the box (-0.5, -0.5, W - 0.5, H - 0.5) at W by H pixels
/// puts every mesh pixel centre on the same output pixel.
struct ViewBox {
  double x0 = 0, y0 = 0, x1 = 1, y1 = 1;
};

/// The smallest box centred on the bounding box of every point in `frames` with the aspect ratio
/// width : height, grown by `margin` on each side (a fraction of its size, e.g. 0.05).
/// @throws InvalidInput if there is no point, a coordinate is not finite, width or height is not
///   positive or margin is negative.
ViewBox fit_view_box(const std::vector<const Points2*>& frames, int width, int height,
                     double margin);

}  // namespace morphkit
