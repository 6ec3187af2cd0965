// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <string>

#include "core/triangulation/compatible_mesh.h"
#include "formats/json_compatible_mesh.h"

namespace morphkit {

/// Reads a compatible-mesh JSON file ("-" = stdin, called "<stdin>" in messages) and refuses it
/// unless it is a valid mesh: read_compatible_mesh_json() for the structure, then
/// check_compatible_mesh() for the geometry (flipped triangles, indices out of range, mismatched
/// counts, not a disk, ...), so that tools never process an invalid mesh.
/// @throws FormatError "<file>: not a valid compatible mesh: <problem>" (exit code 3), or the
///   reader's FormatError.
/// @param tool  named in the refusal of a keyframe sequence (K > 2 shapes, version 3).
CompatibleMesh read_compatible_mesh_file(const std::string& path,
                                         MeshProvenance* provenance = nullptr,
                                         const std::string& tool = "this tool");

}  // namespace morphkit
