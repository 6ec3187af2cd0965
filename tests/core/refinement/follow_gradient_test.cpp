// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/refinement/follow_gradient.h"

#include <catch2/catch.hpp>

using morphkit::follow_gradient;
using morphkit::Vec2;

namespace {

// Accepts a point that lowers (sign -1) or raises (sign +1) f, as the smoothers do.
struct Walk {
  Vec2 best;
  int accepted = 0;
};

}  // namespace

TEST_CASE("follow_gradient: descends a bowl to its bottom and climbs a cap to its top") {
  const Vec2 centre(0.3, -0.2);
  const auto bowl = [&](const Vec2& p) { return (p - centre).squaredNorm(); };
  for (const double sign : {-1.0, 1.0}) {
    const auto f = [&](const Vec2& p) { return -sign * bowl(p); };  // up a cap when sign is +1
    Walk w{Vec2(1.0, 1.0)};
    const auto try_point = [&](const Vec2& p) {
      if (!(sign * (f(p) - f(w.best)) > 0.0)) return false;
      w.best = p;
      ++w.accepted;
      return true;
    };
    follow_gradient(f, try_point, w.best, sign, 40, 1e-7, 2.0, 1e-6);
    CHECK(w.accepted > 0);
    CHECK((w.best - centre).norm() < 1e-3);
  }
}

TEST_CASE("follow_gradient: stops at once on a flat function and within `rounds`") {
  int calls = 0;
  const auto flat = [](const Vec2&) { return 1.0; };
  Vec2 best(0, 0);
  const auto count = [&](const Vec2&) {
    ++calls;
    return false;
  };
  follow_gradient(flat, count, best, 1.0, 5, 1e-6, 1.0, 1e-3);
  CHECK(calls == 0);
  const auto tilted = [](const Vec2& p) { return p.x(); };
  const auto accept = [&](const Vec2& p) {
    ++calls;
    best = p;
    return true;
  };
  follow_gradient(tilted, accept, best, 1.0, 3, 1e-6, 1.0, 1e-3);
  CHECK(calls == 3);
  CHECK(best.x() == Approx(3.0));
}
