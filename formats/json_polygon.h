// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <cstddef>
#include <istream>
#include <ostream>
#include <string>
#include <vector>

#include "core/geometry/polygon.h"

namespace morphkit {

/// Limits on untrusted polygon files (docs/robustness.md): the file size, which bounds the memory
/// of the JSON tree, and the vertex count.
constexpr std::size_t kMaxPolygonJsonBytes = std::size_t{16} << 20;
constexpr std::size_t kMaxPolygonVertices = 250000;

/// Reads polygon JSON: `{"version": 1, "polygon": [[x, y], ...]}`, or version 2 with holes:
/// `{"version": 2, "polygon": [...], "holes": [[[x, y], ...], ...]}` (docs/formats.md).
/// "version" is optional; other fields are ignored. Numbers may be integers or floats of any
/// magnitude a double holds. Geometry is not checked (see polygon_with_holes_problem()).
/// @param name   file name used in error messages.
/// @param holes  receives one #H_k by 2 loop per hole in file order; when null, a file with a
///   non-empty "holes" is refused (FormatError), never silently filled.
/// @return #P by 2 outer-loop vertices in file order.
/// @throws FormatError naming the JSON path of the problem ("polygon[3][1]: expected a number",
///   "holes: needs version 2"), or for a file over the limits above (the vertex limit counts
///   every loop).
Points2 read_polygon_json(std::istream& in, const std::string& name,
                          std::vector<Points2>* holes = nullptr);

/// Writes polygon JSON, one vertex per line, numbers in shortest round-trip form: "version": 1
/// without holes (the format of every earlier file), "version": 2 with a "holes" array.
/// @param P  #P by 2, finite; holes: each #H_k by 2, finite.
/// @throws InvalidInput for a non-finite coordinate.
void write_polygon_json(std::ostream& out, const Points2& P,
                        const std::vector<Points2>& holes = {});

}  // namespace morphkit
