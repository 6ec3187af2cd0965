// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Texture coordinates of a mesh in an image's pixel frame, shared by the OBJ and glTF writers.
#include "core/geometry/polygon.h"

namespace morphkit {

/// Texture coordinates of mesh points in a pixel frame of `width` x `height` pixels (x right,
/// y down, the centre of pixel (c, r) at (c, r): the silhouette convention, the one morph-render
/// samples textures with): u = (x + 0.5) / width, v = (y + 0.5) / height, v counted from the
/// image's top row as glTF counts it (OBJ's `vt` is 1 - v). Pixel centres map to texel centres,
/// so a mesh inside the frame's pixel centres gets u, v in [0, 1].
/// @param V  #V by 2 mesh points, in pixels.
/// @return #V by 2 (u, v).
/// @throws InvalidInput if width or height is below 1.
Points2 texture_coordinates(const Points2& V, int width, int height);

}  // namespace morphkit
