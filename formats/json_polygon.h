// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <cstddef>
#include <istream>
#include <ostream>
#include <string>
#include <vector>

#include "core/geometry/polygon.h"
#include "core/geometry/polygon_with_holes.h"

namespace morphkit {

/// Limits on untrusted polygon files (docs/robustness.md): the file size, which bounds the memory
/// of the JSON tree, and the vertex count.
constexpr std::size_t kMaxPolygonJsonBytes = std::size_t{16} << 20;
constexpr std::size_t kMaxPolygonVertices = 250000;

/// Reads polygon JSON: `{"version": 1, "polygon": [[x, y], ...]}`, version 2 with holes:
/// `{"version": 2, "polygon": [...], "holes": [[[x, y], ...], ...]}`, or version 3 of several
/// parts: `{"version": 3, "components": [{"polygon": [...], "holes": [...]}, ...]}` (each entry
/// one part, "holes" optional; docs/formats.md). "version" is optional before 3; other fields
/// are ignored. Numbers may be integers or floats of any magnitude a double holds. Geometry is
/// not checked (see parts_problem()).
/// @param name   file name used in error messages.
/// @param holes  receives one #H_k by 2 loop per hole of part 0 in file order; when null, a file
///   with a non-empty "holes" is refused (FormatError), never silently filled.
/// @param more_parts  receives parts 1, 2, ... of a version 3 file; when null, a file of several
///   parts is refused (FormatError), never silently dropped.
/// @return #P by 2 outer-loop vertices of part 0 in file order.
/// @throws FormatError naming the JSON path of the problem ("polygon[3][1]: expected a number",
///   "holes: needs version 2", "components[1].polygon: ..."), or for a file over the limits above
///   (the vertex limit counts every loop).
Points2 read_polygon_json(std::istream& in, const std::string& name,
                          std::vector<Points2>* holes = nullptr,
                          std::vector<PolygonWithHoles>* more_parts = nullptr);

/// Writes polygon JSON, one vertex per line, numbers in shortest round-trip form: "version": 1
/// without holes (the format of every earlier file), "version": 2 with a "holes" array, "version"
/// 3 with "components" when more_parts is not empty (part 0 is P and holes).
/// @param P  #P by 2, finite; holes: each #H_k by 2, finite; more_parts: every loop finite.
/// @throws InvalidInput for a non-finite coordinate.
void write_polygon_json(std::ostream& out, const Points2& P, const std::vector<Points2>& holes = {},
                        const std::vector<PolygonWithHoles>& more_parts = {});

}  // namespace morphkit
