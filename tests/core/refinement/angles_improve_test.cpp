// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/refinement/angles_improve.h"

#include <catch2/catch.hpp>

using morphkit::angles_improve;
using morphkit::kAngleTie;

TEST_CASE("angles_improve: sorted lexicographic order, the smallest angle compared exactly") {
  CHECK(angles_improve({30, 20, 130}, {20, 20, 140}));  // the second smallest rises
  CHECK_FALSE(angles_improve({20, 20, 140}, {30, 20, 130}));
  CHECK(angles_improve({90, 45, 45}, {30, 60, 90}));  // order of the input does not matter
  // A rise below the tie tolerance is a tie, a tie is no improvement.
  CHECK_FALSE(angles_improve({20, 30 + 0.5 * kAngleTie, 130}, {20, 30, 130}));
  CHECK_FALSE(angles_improve({20, 30, 130}, {20, 30, 130}));
  // The smallest may not drop even by less than the tolerance.
  CHECK_FALSE(angles_improve({20 - 0.5 * kAngleTie, 60, 100}, {20, 30, 130}));
  CHECK_FALSE(angles_improve({}, {}));
  CHECK_FALSE(angles_improve({30, 60, 90}, {20, 30}));
}
