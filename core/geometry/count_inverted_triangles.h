// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include "core/geometry/polygon.h"

namespace morphkit {

/// The triangles of F (#F by 3, indices into V) that are not counter-clockwise in V (#V by 2):
/// orient2 of their corners is not > 0 (zero area and NaN count as inverted).
/// Indices are not checked.
int count_inverted_triangles(const Points2& V, const Triangles& F);

}  // namespace morphkit
