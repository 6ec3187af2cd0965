// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// A polygon with holes: one outer loop and any number of hole loops (one part of a shape).
#include <vector>

#include "core/geometry/polygon.h"

namespace morphkit {

/// One connected part of a planar shape. Valid (polygon_with_holes_problem()) when every loop is
/// a simple polygon, each hole lies strictly inside `outer`, and no two loops touch or nest.
/// Each loop may have either orientation.
struct PolygonWithHoles {
  Points2 outer;               ///< #O by 2 outer loop
  std::vector<Points2> holes;  ///< each #H_k by 2, one loop per hole
};

}  // namespace morphkit
