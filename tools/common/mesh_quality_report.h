// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include "core/triangulation/mesh_quality.h"
#include "formats/report.h"

namespace morphkit::tools {

/// Adds the mesh quality fields shared by the tools that make or change a compatible mesh:
/// vertices, steiner_points, triangles, source.{min_angle,pct_le_10,pct_le_15,pct_le_20},
/// the same for target, and mean_edge_deformation (angles in degrees, percentages in 0..100).
void set_mesh_quality(Report& report, const MeshQuality& quality);

}  // namespace morphkit::tools
