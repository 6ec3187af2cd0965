// SPDX-License-Identifier: GPL-3.0-or-later
#include "formats/read_keyframe_mesh_file.h"

#include <sstream>

#include "core/triangulation/check_keyframe_mesh.h"
#include "formats/format_error.h"
#include "formats/input_name.h"
#include "formats/read_text_file.h"

namespace morphkit {

KeyframeMesh read_keyframe_mesh_file(const std::string& path, MeshProvenance* provenance,
                                     TriangleLayers* layers) {
  const std::string name = input_name(path);
  const std::string text = read_text_file(path, kMaxCompatibleMeshJsonBytes);
  std::istringstream in(text);
  std::vector<ShapeProvenance> p;
  KeyframeMesh mesh = read_keyframe_mesh_json(in, name, &p);
  if (mesh.shapes.size() == 2) {
    // Again as a pair, for what only pairs carry (posed meshes' layers).
    std::istringstream again(text);
    const CompatibleMesh pair = read_compatible_mesh_json(again, name, provenance);
    // The pair's check: a posed source (with depth) may overlap itself.
    const MeshValidity validity = check_compatible_mesh(pair);
    if (!validity.ok) throw FormatError(name, "not a valid compatible mesh: " + validity.problem);
    if (layers) *layers = pair.layers;
    return KeyframeMesh::from_pair(pair);
  }
  if (provenance) {
    const ShapeProvenance &s = p.front(), &t = p.back();
    *provenance = {s.file,        t.file,         s.image,       t.image,
                   s.image_width, s.image_height, t.image_width, t.image_height};
  }
  const MeshValidity validity = check_keyframe_mesh(mesh);
  if (!validity.ok) throw FormatError(name, "not a valid compatible mesh: " + validity.problem);
  return mesh;
}

}  // namespace morphkit
