// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include "core/geometry/vec2.h"

namespace morphkit {

/// Exact sign of the orientation of (a, b, c): +1 if c is left of the directed line a->b
/// (counter-clockwise turn), -1 if right, 0 if collinear. Shewchuk's floating-point filter of
/// orient2d with an exact expansion-arithmetic fallback, so the sign never depends on rounding.
/// Inputs must be finite.
int orient2d_sign(const Vec2& a, const Vec2& b, const Vec2& c);

}  // namespace morphkit
