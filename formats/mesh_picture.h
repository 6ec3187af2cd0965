// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <string>

#include "core/triangulation/compatible_mesh.h"

namespace morphkit {

/// How to draw a compatible mesh pair.
struct MeshPictureOptions {
  int panel_size = 512;            ///< each mesh is drawn in a panel_size x panel_size square
  double thin_angle_deg = 15.0;    ///< triangles with a smallest angle at or below this are highlighted
  bool y_down = true;              ///< true: y grows downwards (image pixel frame), as for silhouettes
};

/// Writes a PNG with the source mesh (left) and target mesh (right) side by side, anti-aliased:
/// triangles filled light grey, thin ones (per mesh) in red, edges dark, boundary thick, Steiner
/// points as dots, and a one-line caption per panel (vertices, Steiner points, min angle).
/// Atomic (temporary file + rename). @throws OutputError if it cannot be written.
void write_mesh_picture(const std::string& path, const CompatibleMesh& mesh,
                        const MeshPictureOptions& options = {});

}  // namespace morphkit
