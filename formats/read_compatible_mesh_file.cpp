// SPDX-License-Identifier: GPL-3.0-or-later
#include "formats/read_compatible_mesh_file.h"

#include <sstream>

#include "core/triangulation/check_compatible_mesh.h"
#include "formats/format_error.h"
#include "formats/input_name.h"
#include "formats/read_text_file.h"

namespace morphkit {

CompatibleMesh read_compatible_mesh_file(const std::string& path, MeshProvenance* provenance,
                                         const std::string& tool) {
  const std::string name = input_name(path);
  std::istringstream in(read_text_file(path, kMaxCompatibleMeshJsonBytes));
  CompatibleMesh mesh = read_compatible_mesh_json(in, name, provenance, tool);
  const MeshValidity validity = check_compatible_mesh(mesh);
  if (!validity.ok) throw FormatError(name, "not a valid compatible mesh: " + validity.problem);
  return mesh;
}

}  // namespace morphkit
