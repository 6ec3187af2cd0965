// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include "core/geometry/vec2.h"

namespace morphkit {

/// Whether triangle (a, b, c) is counter-clockwise with a margin relative to its size: twice its
/// signed area above 1e-12 times its longest squared edge, so that a triangle accepted here stays
/// positive under the double-precision check of check_compatible_mesh() and a JSON round trip.
/// A degenerate or clockwise triangle gives false.
bool clearly_positive(const Vec2& a, const Vec2& b, const Vec2& c);

}  // namespace morphkit
