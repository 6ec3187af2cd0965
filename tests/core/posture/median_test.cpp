// SPDX-License-Identifier: GPL-3.0-or-later
// median(): the element of rank n / 2, 0 for none.
#include "core/posture/median.h"

#include <catch2/catch.hpp>

using namespace morphkit;

TEST_CASE("median: rank n / 2 of unsorted values, 0 when empty", "[posture]") {
  CHECK(median({}) == 0);
  CHECK(median({7}) == 7);
  CHECK(median({3, 1, 2}) == 2);
  CHECK(median({4, 1, 3, 2}) == 3);  // the upper of the two middle values
  CHECK(median({5, -1, 5, 5, 0}) == 5);
}
