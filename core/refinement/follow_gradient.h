// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <cmath>

#include "core/geometry/vec2.h"

namespace morphkit {

/// Up to `rounds` steps from `best` along the central-difference gradient of f (step h), up
/// (sign +1) or down (sign -1): each tries lengths from `step`, halving while above `min_step`,
/// and stops at the first point that try_point() accepts; the walk stops when no length is
/// accepted or the gradient is zero or not finite. `best` is the caller's current point, which
/// try_point() updates when it accepts (so each round starts from the last accepted point).
/// Used by the one-vertex smoothers of refinement (mesh units; f and try_point decide validity).
template <class F, class Try>
void follow_gradient(const F& f, const Try& try_point, const Vec2& best, double sign, int rounds,
                     double h, double step, double min_step) {
  for (int round = 0; round < rounds; ++round) {
    const Vec2 g(f(best + Vec2(h, 0)) - f(best - Vec2(h, 0)),
                 f(best + Vec2(0, h)) - f(best - Vec2(0, h)));
    if (!(g.norm() > 0.0) || !std::isfinite(g.norm())) return;
    const Vec2 dir = sign * g.normalized();
    bool stepped = false;
    for (double s = step; s > min_step && !stepped; s *= 0.5)
      stepped = try_point(Vec2(best + s * dir));
    if (!stepped) return;
  }
}

}  // namespace morphkit
