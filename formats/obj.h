// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <ostream>

#include "core/geometry/polygon.h"

namespace morphkit {

/// Writes a Wavefront OBJ: a comment line with the counts, `v x y 0` per vertex, `f a b c`
/// (1-based) per triangle. Readable by Blender and MeshLab. Numbers in shortest round-trip form
/// (at most 17 significant digits, exact).
/// @param V  #V by 2, finite. @param F  #F by 3 indices into V.
/// @throws InvalidInput for a non-finite coordinate or an index out of range.
void write_obj(std::ostream& out, const Points2& V, const Triangles& F);

}  // namespace morphkit
