// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Per-triangle drawing layers of a mesh that may overlap itself (a posed body, thesis ch. 6).
#include <string>
#include <vector>

#include <Eigen/Core>

namespace morphkit {

/// Optional per-triangle data that says how overlapping parts of a mesh are drawn.
/// Every field is either empty (absent) or has one entry per triangle.
struct TriangleLayers {
  Eigen::VectorXd depth;                ///< #F drawing depth, larger in front; empty: none
  Eigen::VectorXi part;                 ///< #F index into part_names; empty: none
  std::vector<std::string> part_names;  ///< the parts' names (non-empty iff `part` is given)

  bool empty() const { return depth.size() == 0 && part.size() == 0; }
};

/// Checks `layers` against a mesh of `triangles` triangles: each field empty or of that size,
/// depths finite, every part index in 0..part_names.size()-1, part names non-empty and only
/// given together with `part`.
/// @throws InvalidInput naming the first problem ("depth: 3 values for 4 triangles").
void check_triangle_layers(const TriangleLayers& layers, long triangles);

}  // namespace morphkit
