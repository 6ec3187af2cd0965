// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// ct-triangulate: reading and checking one input shape.
#include <string>

#include "formats/read_polygon.h"
#include "tools/common/log.h"
#include "tools/ct-triangulate/args.h"

namespace morphkit::tools::ct_triangulate {

/// Reads a polygon JSON or silhouette (read_polygon() with the --simplify, --threshold and
/// --min-area options), prints each note of the reader as a warning and validates the shape
/// (validate_polygon(), polygon_with_holes_problem() with holes, parts_problem() with several
/// parts).
/// @throws InvalidInput / FormatError naming the file and the problem (exit code 3).
PolygonInput read_shape(const std::string& file, const Args& a, const Log& log);

}  // namespace morphkit::tools::ct_triangulate
