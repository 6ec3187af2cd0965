// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <ostream>

#include "core/geometry/polygon.h"

namespace morphkit {

/// Writes a Wavefront OBJ: `v x y 0` per vertex, `f a b c` (1-based) per triangle.
/// Readable by Blender and MeshLab. 17 significant digits.
void write_obj(std::ostream& out, const Points2& V, const Triangles& F);

}  // namespace morphkit
