// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <cstddef>
#include <istream>
#include <ostream>
#include <string>
#include <vector>

#include "core/triangulation/compatible_mesh.h"
#include "core/triangulation/keyframe_mesh.h"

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

/// Optional fields stored beside one shape of a keyframe mesh (MeshProvenance's per-side fields).
struct ShapeProvenance {
  std::string file;   ///< input the polygon came from ("" = omit)
  std::string image;  ///< when the shape was a silhouette: the image path
  int image_width = 0, image_height = 0;
};

/// Writes the compatible-mesh JSON (docs/formats.md, "type": "compatible_mesh"): "version": 1 for
/// a mesh without holes (byte for byte the format of earlier releases), "version": 2 with a
/// "holes" array (one vertex loop per hole) after "boundary", "version": 4 for a valid mesh of
/// several parts (check_compatible_mesh(), mesh_components()): "boundary" and "holes" of part 0,
/// then "components", one object per further part with its "boundary" and any "holes".
/// Coordinates are printed in shortest round-trip form (at most 17 significant digits, exact),
/// keys in a fixed order, one vertex or triangle per line; provenance fields only when non-empty.
/// @throws InvalidInput if the counts differ, a coordinate is non-finite or an index is out of
///   range (a file this reader would refuse is never written).
void write_compatible_mesh_json(std::ostream& out, const CompatibleMesh& mesh,
                                const MeshProvenance& provenance = {});

/// Size limit of a compatible-mesh file (docs/robustness.md); bounds the memory of the JSON tree.
constexpr std::size_t kMaxCompatibleMeshJsonBytes = std::size_t{128} << 20;

/// Writes a keyframe mesh: with 2 shapes exactly write_compatible_mesh_json() of pair(0, 1)
/// (version 1 or 2, byte for byte); with K > 2 "version": 3, whose "shapes" array holds one object
/// per shape ("vertices", then the provenance fields) in place of "source" and "target", then
/// "triangles", "boundary" and any "holes" as in version 2.
/// @param provenance  empty, or one entry per shape.
/// @throws InvalidInput for fewer than 2 shapes, a provenance count that differs, vertex counts
///   that differ, a non-finite coordinate or an index out of range.
void write_keyframe_mesh_json(std::ostream& out, const KeyframeMesh& mesh,
                              const std::vector<ShapeProvenance>& provenance = {});

/// Reads a compatible-mesh JSON. Checks types, version, counts and index ranges (not geometry:
/// use check_compatible_mesh()).
/// @param name  file name used in error messages.
/// @param tool  the reading tool, named when the file holds K > 2 shapes (version 3):
///   "<name>: the mesh has 3 shapes: keyframe sequences are not supported by <tool> yet".
/// @throws FormatError with the JSON path of the problem ("triangles[5][2]: integer 12 out of range
///   [0, 11]"), e.g. wrong "type", "version" other than 1..3, missing field, wrong type, target and
///   source vertex counts differing, num_input_vertices outside [3, #V], boundary or a hole
///   shorter than 3, "holes" in a version 1 file, "components" other than in version 4 (where it
///   is required), or a file over kMaxCompatibleMeshJsonBytes.
///   Versions 1, 2 and 4 are read (version 4's parts flattened into mesh.holes: part 0's holes,
///   then each further part's boundary and holes); version 3 is refused unless it holds 2 shapes
///   (it never does when written by write_keyframe_mesh_json()).
CompatibleMesh read_compatible_mesh_json(std::istream& in, const std::string& name,
                                         MeshProvenance* provenance = nullptr,
                                         const std::string& tool = "this tool");

/// Reads a compatible-mesh JSON of any version: versions 1, 2 and 4 as 2 shapes (source, target),
/// version 3 as its "shapes" (at least 3). The same structural checks as
/// read_compatible_mesh_json() (the layers of a posed mesh are not read); geometry is checked by
/// check_keyframe_mesh(). @throws FormatError with the JSON path of the problem.
KeyframeMesh read_keyframe_mesh_json(std::istream& in, const std::string& name,
                                     std::vector<ShapeProvenance>* provenance = nullptr);

}  // namespace morphkit
