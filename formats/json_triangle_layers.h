// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Internal to formats/json_*.cpp: the optional per-triangle "depth", "parts" and "part_names"
/// fields shared by the compatible-mesh and morph-frames JSON (docs/formats.md).
#include <ostream>

#include "core/geometry/triangle_layers.h"
#include "formats/json_checker.h"

namespace morphkit {

/// Writes each present field as one line `  "key": [...],` (two-space indent, trailing comma).
/// The caller checks the layers first (check_triangle_layers()).
void write_triangle_layers(std::ostream& out, const TriangleLayers& layers);

/// Reads the optional fields of `root` for a mesh of `triangles` triangles.
/// @throws FormatError with the JSON path of a wrong count, type or part index.
TriangleLayers read_triangle_layers(const JsonChecker& check, const JsonChecker::Json& root,
                                    long triangles);

}  // namespace morphkit
