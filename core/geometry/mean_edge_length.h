// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include "core/geometry/polygon.h"

namespace morphkit {

/// Mean length of the 3 #F triangle edges of F (#F by 3, indices into V, #V by 2); an edge shared
/// by two triangles counts twice. Units of V.
/// @throws InvalidInput if F is empty or an index is out of range.
double mean_edge_length(const Points2& V, const Triangles& F);

}  // namespace morphkit
