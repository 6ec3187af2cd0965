// SPDX-License-Identifier: GPL-3.0-or-later
#include "tools/common/require_valid_mesh.h"

#include <sstream>

#include "core/errors.h"
#include "core/triangulation/check_compatible_mesh.h"
#include "formats/json_compatible_mesh.h"

namespace morphkit::tools {

void require_valid_mesh(const CompatibleMesh& mesh, const std::string& json) {
  const char* hint = " (hint: this is a bug; please report it with the input files)";
  MeshValidity validity = check_compatible_mesh(mesh);
  if (!validity.ok) {
    throw SolverError("internal error: the output mesh is invalid: " + validity.problem + hint);
  }
  if (json.empty()) return;
  std::istringstream in(json);
  validity = check_compatible_mesh(read_compatible_mesh_json(in, "the output mesh JSON"));
  if (!validity.ok) {
    throw SolverError("internal error: the output mesh JSON reads back as an invalid mesh: " +
                      validity.problem + hint);
  }
}

}  // namespace morphkit::tools
