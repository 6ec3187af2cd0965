// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The Wavefront material library (.mtl) that names the texture of a textured OBJ.
#include <ostream>
#include <string>

namespace morphkit {

/// The name of the one material of a textured OBJ (`usemtl texture`).
constexpr const char* kObjMaterial = "texture";

/// Writes a .mtl with one material, kObjMaterial: white, unlit (`illum 0`), its diffuse colour
/// the image `texture` (`map_Kd`, a path relative to the .mtl's folder, as Blender and MeshLab
/// resolve it).
/// @throws InvalidInput if `texture` is empty or holds a line break.
void write_obj_material(std::ostream& out, const std::string& texture);

}  // namespace morphkit
