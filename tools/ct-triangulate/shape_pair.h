// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// ct-triangulate: reading, checking and matching the two input shapes.
#include <string>
#include <vector>

#include "core/geometry/polygon_with_holes.h"
#include "core/triangulation/correspondence.h"
#include "formats/read_polygon.h"
#include "tools/common/log.h"
#include "tools/ct-triangulate/args.h"

namespace morphkit::tools::ct_triangulate {

/// The two inputs as read, and the corresponding shapes to triangulate.
struct ShapePair {
  PolygonInput source, target;  ///< as read (notes already printed)
  Correspondence outer;         ///< of the outer loops (identity, anchors or resampled)
  PolygonWithHoles P, Q;        ///< outer loops from `outer`, holes matched (hole_correspondence.h)
  std::vector<std::string> hole_lines;  ///< how the holes were matched, for -v
};

/// Reads SOURCE and TARGET, prints every note of the readers (ignored holes and parts) as a
/// warning, validates each shape (validate_polygon(), or polygon_with_holes_problem() with
/// holes), refuses different numbers of holes naming both counts, and matches the outer loops
/// (identity for equal counts, else --match at --vertices; --anchors apply to the outer loops)
/// and the holes (correspond_holes()).
/// @throws InvalidInput / FormatError naming the file and the problem (exit code 3).
ShapePair read_shape_pair(const Args& a, const Log& log);

}  // namespace morphkit::tools::ct_triangulate
