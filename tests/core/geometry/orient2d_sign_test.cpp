// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/geometry/orient2d_sign.h"

#include <catch2/catch.hpp>

namespace {

using morphkit::orient2d_sign;
using morphkit::Vec2;

TEST_CASE("orient2d_sign: left, right and collinear") {
  CHECK(orient2d_sign(Vec2(0, 0), Vec2(1, 0), Vec2(0, 1)) == 1);
  CHECK(orient2d_sign(Vec2(0, 0), Vec2(1, 0), Vec2(0, -1)) == -1);
  CHECK(orient2d_sign(Vec2(0, 0), Vec2(1, 1), Vec2(3, 3)) == 0);
}

TEST_CASE("orient2d_sign: exact where the naive determinant rounds wrongly") {
  // Points on the line y = x offset by one ulp: the naive formula gives 0 for some of these.
  const double x = 0.5 + 0x1.0p-52;
  CHECK(orient2d_sign(Vec2(12, 12), Vec2(24, 24), Vec2(x, 0.5)) == -1);
  CHECK(orient2d_sign(Vec2(12, 12), Vec2(24, 24), Vec2(0.5, x)) == 1);
  CHECK(orient2d_sign(Vec2(12, 12), Vec2(24, 24), Vec2(0.5, 0.5)) == 0);
  // Swapping two points flips the sign.
  CHECK(orient2d_sign(Vec2(24, 24), Vec2(12, 12), Vec2(x, 0.5)) == 1);
}

}  // namespace
