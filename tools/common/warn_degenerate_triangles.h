// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include "core/triangulation/mesh_quality.h"
#include "tools/common/log.h"

namespace morphkit::tools {

/// Warns on the log (always shown) when either mesh of `quality` has numerically degenerate
/// triangles (AngleStats::degenerate_triangles), naming how many in each mesh.
/// @return whether it warned.
bool warn_degenerate_triangles(const Log& log, const MeshQuality& quality);

}  // namespace morphkit::tools
