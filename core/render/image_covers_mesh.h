// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Whether a texture image holds every vertex of the mesh it is mapped onto.
#include "core/geometry/polygon.h"

namespace morphkit {

/// The first vertex of `mesh` (#V by 2, mesh units) that falls outside an image of width by
/// height pixels, or -1 when none does. Mesh point (x, y) is image point
/// ((x + 0.5) scale_x - 0.5, (y + 0.5) scale_y - 0.5), pixel centres at integers (the convention
/// of RenderOptions); the image covers [-0.5, width - 0.5] x [-0.5, height - 0.5].
/// A non-finite vertex is outside.
int first_vertex_outside_image(const Points2& mesh, int width, int height, double scale_x,
                               double scale_y);

}  // namespace morphkit
