// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/geometry/pi.h"

#include <catch2/catch.hpp>
#include <cmath>

TEST_CASE("pi: the double nearest pi, equal to acos(-1) and 4 atan(1)", "[geometry]") {
  CHECK(morphkit::kPi == std::acos(-1.0));
  CHECK(morphkit::kPi == 4.0 * std::atan(1.0));
  CHECK(std::sin(morphkit::kPi) > 0);  // the double is below pi, sin of it a tiny positive
  CHECK(std::sin(morphkit::kPi) < 1.3e-16);
}
