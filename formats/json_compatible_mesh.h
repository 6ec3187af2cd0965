// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <cstddef>
#include <istream>
#include <ostream>
#include <string>

#include "core/triangulation/compatible_mesh.h"

namespace morphkit {

/// Optional fields stored beside a compatible mesh (extra JSON fields of the contract).
struct MeshProvenance {
  std::string source_file;  ///< input the source polygon came from ("" = omit)
  std::string target_file;
  /// when the source was a silhouette: the image path, so textures line up
  std::string source_image;
  std::string target_image;
  int source_image_width = 0, source_image_height = 0;
  int target_image_width = 0, target_image_height = 0;
};

/// Writes the compatible-mesh JSON (docs/formats.md, "type": "compatible_mesh"): "version": 1 for
/// a mesh without holes (byte for byte the format of earlier releases), "version": 2 with a
/// "holes" array (one vertex loop per hole) after "boundary".
/// Coordinates are printed in shortest round-trip form (at most 17 significant digits, exact),
/// keys in a fixed order, one vertex or triangle per line; provenance fields only when non-empty.
/// @throws InvalidInput if the counts differ, a coordinate is non-finite or an index is out of
///   range (a file this reader would refuse is never written).
void write_compatible_mesh_json(std::ostream& out, const CompatibleMesh& mesh,
                                const MeshProvenance& provenance = {});

/// Size limit of a compatible-mesh file (docs/robustness.md); bounds the memory of the JSON tree.
constexpr std::size_t kMaxCompatibleMeshJsonBytes = std::size_t{128} << 20;

/// Reads a compatible-mesh JSON. Checks types, version, counts and index ranges (not geometry:
/// use check_compatible_mesh()).
/// @param name  file name used in error messages.
/// @throws FormatError with the JSON path of the problem ("triangles[5][2]: integer 12 out of range
///   [0, 11]"), e.g. wrong "type", "version" other than 1, missing field, wrong type, target and
///   source vertex counts differing, num_input_vertices outside [3, #V], boundary or a hole
///   shorter than 3, "holes" in a version 1 file, or a file over kMaxCompatibleMeshJsonBytes.
///   Versions 1 and 2 are read.
CompatibleMesh read_compatible_mesh_json(std::istream& in, const std::string& name,
                                         MeshProvenance* provenance = nullptr);

}  // namespace morphkit
