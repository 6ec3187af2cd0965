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
  Correspondence outer;         ///< of part 0's outer loops (identity, anchors or resampled)
  /// the parts, P[k] matched to Q[k] (match_parts()), outer loops corresponded (part 0's from
  /// `outer`), holes matched (hole_correspondence.h); one entry each for a shape of one part
  std::vector<PolygonWithHoles> P, Q;
  std::vector<std::string> lines;  ///< how parts and holes were matched, for -v
};

/// Reads SOURCE and TARGET, prints every note of the readers (ignored holes and parts) as a
/// warning, validates each shape (read_shape()), refuses different numbers of parts, or of holes
/// in a matched pair of parts, naming both counts, matches the parts (match_parts()), the outer
/// loops of each pair (identity for equal counts and orientations, else --match at --vertices or
/// the larger count; --anchors apply to a shape of one part only) and the holes
/// (correspond_holes()).
/// @throws InvalidInput / FormatError naming the file and the problem (exit code 3).
ShapePair read_shape_pair(const Args& a, const Log& log);

}  // namespace morphkit::tools::ct_triangulate
