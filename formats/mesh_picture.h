// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <string>

#include "core/triangulation/compatible_mesh.h"

namespace morphkit {

/// How to draw a compatible mesh pair.
struct MeshPictureOptions {
  /// Each mesh is drawn in a panel_size x panel_size square (64..8192). Default 512.
  int panel_size = 512;
  /// Triangles with a smallest angle at or below this (degrees) are highlighted: red at or below
  /// half of it, orange above. Default 15.
  double thin_angle_deg = 15.0;
  /// true: y grows downwards (image pixel frame), as for silhouettes. Default true.
  bool y_down = true;
};

/// Writes a PNG with the source mesh (left) and target mesh (right) side by side, anti-aliased:
/// triangles filled light grey, thin ones (per mesh) in red or orange, edges dark, boundary thick,
/// Steiner points (index >= num_input_vertices) as blue dots, and a one-line caption per panel
/// (vertices, Steiner points, triangles, min angle, thin count). Each panel fits its own mesh with
/// a margin, keeping the aspect ratio. Indices out of range are skipped, not drawn.
/// Atomic (temporary file + rename). @throws OutputError if it cannot be written.
/// @throws InvalidInput for a panel size outside 64..8192 or a non-finite coordinate.
void write_mesh_picture(const std::string& path, const CompatibleMesh& mesh,
                        const MeshPictureOptions& options = {});

}  // namespace morphkit
