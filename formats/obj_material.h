// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The Wavefront material library (.mtl) that names the texture of a textured OBJ.
#include <string>

namespace morphkit {

/// The name of the one material of a textured OBJ (`usemtl texture`).
constexpr const char* kObjMaterial = "texture";

/// Writes the .mtl file `path` (atomically) with one material, kObjMaterial: white, unlit
/// (`illum 0`), its diffuse colour the image `texture` (`map_Kd`), named by its path relative to
/// the .mtl's folder, as Blender and MeshLab resolve it.
/// @throws InvalidInput if `texture` is empty or holds a line break.
/// @throws OutputError if the file cannot be written.
void write_obj_material(const std::string& path, const std::string& texture);

}  // namespace morphkit
