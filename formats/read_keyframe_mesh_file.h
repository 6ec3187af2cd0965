// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <string>

#include "core/geometry/triangle_layers.h"
#include "core/triangulation/keyframe_mesh.h"
#include "formats/json_compatible_mesh.h"

namespace morphkit {

/// Reads a compatible-mesh JSON of any version ("-" = stdin, "<stdin>" in messages) and refuses
/// it unless it is a valid mesh. Two shapes (versions 1 and 2): exactly as
/// read_compatible_mesh_file(), the same messages, with the layers and provenance of the pair.
/// K > 2 (version 3): read_keyframe_mesh_json() and check_keyframe_mesh(); `provenance` then
/// holds shape 0 as the source and shape K - 1 as the target, `layers` stays empty.
/// @throws FormatError "<file>: not a valid compatible mesh: <problem>" (exit code 3), or the
///   reader's FormatError.
KeyframeMesh read_keyframe_mesh_file(const std::string& path, MeshProvenance* provenance = nullptr,
                                     TriangleLayers* layers = nullptr);

}  // namespace morphkit
