// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <string>
#include <vector>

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
  /// When not empty (one value per triangle, in triangle order, e.g. the edge deformation E),
  /// triangles are coloured by value instead of by angle, the same colour in both panels: a ramp
  /// from light yellow (0) through orange to dark red (value_max and above). Default empty.
  std::vector<double> triangle_values;
  /// Value drawn darkest (> 0). Default 1.
  double value_max = 1.0;
  /// Name of the value in the captions, e.g. "E". Default "value".
  std::string value_label = "value";
};

/// Writes a PNG with the source mesh (left) and target mesh (right) side by side, anti-aliased:
/// triangles filled light grey, thin ones (per mesh) in red or orange (or all coloured by
/// options.triangle_values), edges dark, boundary thick,
/// Steiner points (index >= num_input_vertices) as blue dots, and a one-line caption per panel
/// (vertices, Steiner points, triangles, min angle, thin count). Each panel fits its own mesh with
/// a margin, keeping the aspect ratio. Indices out of range are skipped, not drawn.
/// Atomic (temporary file + rename). @throws OutputError if it cannot be written.
/// @throws InvalidInput for a panel size outside 64..8192, a non-finite coordinate, or
///   triangle_values not empty and not one per triangle, or value_max not > 0.
void write_mesh_picture(const std::string& path, const CompatibleMesh& mesh,
                        const MeshPictureOptions& options = {});

}  // namespace morphkit
