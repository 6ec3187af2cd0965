// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <string>

#include "core/triangulation/compatible_mesh.h"

namespace morphkit::tools {

/// For tools that do not handle meshes with holes yet (issue 22): rather than silently treating
/// hole boundaries as interior (and so corrupting them), refuse the mesh.
/// @param file  the input's name as shown in messages.
/// @throws FormatError (exit code 3) "<file>: holes are not supported by <tool> yet" when
///   mesh.holes is not empty.
void refuse_holes(const CompatibleMesh& mesh, const std::string& file, const std::string& tool);

}  // namespace morphkit::tools
