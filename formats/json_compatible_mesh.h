// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <istream>
#include <ostream>
#include <string>

#include "core/triangulation/compatible_mesh.h"

namespace morphkit {

/// Optional fields stored beside a compatible mesh (extra JSON fields of the contract).
struct MeshProvenance {
  std::string source_file;  ///< input the source polygon came from ("" = omit)
  std::string target_file;
  std::string source_image; ///< when the source was a silhouette: the image path, so textures line up
  std::string target_image;
  int source_image_width = 0, source_image_height = 0;
  int target_image_width = 0, target_image_height = 0;
};

/// Writes the compatible-mesh JSON (docs/formats.md, "type": "compatible_mesh", "version": 1).
/// Coordinates are printed with 17 significant digits (round-trip exact), keys in a fixed order.
void write_compatible_mesh_json(std::ostream& out, const CompatibleMesh& mesh,
                                const MeshProvenance& provenance = {});

/// Reads a compatible-mesh JSON. Checks types, version, counts and index ranges (not geometry:
/// use check_compatible_mesh()).
/// @param name file name used in error messages. @throws FormatError with the JSON path of the problem.
CompatibleMesh read_compatible_mesh_json(std::istream& in, const std::string& name,
                                         MeshProvenance* provenance = nullptr);

}  // namespace morphkit
