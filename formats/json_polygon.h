// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <cstddef>
#include <istream>
#include <ostream>
#include <string>

#include "core/geometry/polygon.h"

namespace morphkit {

/// Limits on untrusted polygon files (docs/robustness.md): the file size, which bounds the memory
/// of the JSON tree, and the vertex count.
constexpr std::size_t kMaxPolygonJsonBytes = std::size_t{16} << 20;
constexpr std::size_t kMaxPolygonVertices = 250000;

/// Reads polygon JSON: `{"version": 1, "polygon": [[x, y], ...]}` (docs/formats.md). "version" is
/// optional; other fields are ignored. Numbers may be integers or floats of any magnitude a double
/// holds. Geometry is not checked (see validate_polygon()).
/// @param name  file name used in error messages.
/// @return #P by 2 vertices in file order.
/// @throws FormatError naming the JSON path of the problem ("polygon[3][1]: expected a number"),
///   or for a file over the limits above.
Points2 read_polygon_json(std::istream& in, const std::string& name);

/// Writes polygon JSON with "version": 1, one vertex per line, numbers in shortest round-trip form.
/// @param P  #P by 2, finite. @throws InvalidInput for a non-finite coordinate.
void write_polygon_json(std::ostream& out, const Points2& P);

}  // namespace morphkit
