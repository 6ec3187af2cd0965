// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// ct-triangulate: which hole of the target goes with each hole of the source, and their vertices.
#include <string>
#include <vector>

#include "core/geometry/polygon_with_holes.h"

namespace morphkit::tools::ct_triangulate {

/// Matched holes: source.holes[k] corresponds to target.holes[k], row by row.
struct HoleCorrespondence {
  std::vector<Points2> source;
  std::vector<Points2> target;
  std::vector<std::string> lines;  ///< one line per pair, for -v: "hole 0 -> target hole 2 (...)"
};

/// Matches the holes of P and Q by match_holes() (position and size in each outer loop's frame),
/// then the vertices of each pair: unchanged when the counts and orientations agree
/// ("identity"), else both resampled to the larger count at equal arc-length steps with the best
/// cyclic shift (automatic_correspondence(), which also reverses the target hole if needed).
/// @throws InvalidInput (naming both files) if the numbers of holes differ.
HoleCorrespondence correspond_holes(const PolygonWithHoles& P, const PolygonWithHoles& Q,
                                    const std::string& source_name, const std::string& target_name);

}  // namespace morphkit::tools::ct_triangulate
