// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Catch2 checks shared by the correspondence tests.
#include <catch2/catch.hpp>

#include "core/geometry/validate_polygon.h"
#include "core/triangulation/correspondence.h"
#include "support/test_polygons.h"

namespace morphkit::test {

/// c resamples P and Q to n points each: both outputs are simple polygons in P's orientation and
/// every output point lies on its input boundary.
inline void check_resampled_polygons(const Correspondence& c, const Points2& P, const Points2& Q,
                                     int n) {
  REQUIRE(c.source.rows() == n);
  REQUIRE(c.target.rows() == n);
  CHECK_NOTHROW(validate_polygon(c.source, "source"));
  CHECK_NOTHROW(validate_polygon(c.target, "target"));
  CHECK((signed_area2(c.source) > 0) == (signed_area2(P) > 0));
  CHECK((signed_area2(c.target) > 0) == (signed_area2(P) > 0));
  for (int i = 0; i < n; ++i) {
    CHECK(distance_to_boundary(P, c.source.row(i)) < 1e-12);
    CHECK(distance_to_boundary(Q, c.target.row(i)) < 1e-12);
  }
}

}  // namespace morphkit::test
