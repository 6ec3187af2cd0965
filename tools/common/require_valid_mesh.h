// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <string>

#include "core/triangulation/compatible_mesh.h"

namespace morphkit::tools {

/// The output check of every tool that produces a compatible mesh: runs check_compatible_mesh()
/// on `mesh` and, when `json` is not empty, also on the mesh read back from that JSON text (what
/// the next tool in a pipeline will see). A tool's own output failing is a bug, not bad input.
/// @throws SolverError (exit code 1) naming the first problem found.
void require_valid_mesh(const CompatibleMesh& mesh, const std::string& json = "");

}  // namespace morphkit::tools
