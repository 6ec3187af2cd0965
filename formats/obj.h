// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <ostream>
#include <string>

#include "core/geometry/polygon.h"
#include "formats/mesh_file_frame.h"

namespace morphkit {

/// What write_obj() adds to the plain mesh.
struct ObjOptions {
  MeshFileFrame frame;  ///< Which way up (mesh_file_frame()). Default: coordinates as stored.
  /// #V by 2 texture coordinates, v from the image's top row (texture_coordinates()), written as
  /// `vt u 1-v` (OBJ's v grows upwards), with faces `f a/a b/b c/c`. Empty (default): none.
  Points2 uv;
  /// A material library (write_obj_material()) named by `mtllib` and used by `usemtl texture`
  /// before the faces. "" (default): none.
  std::string mtllib;
};

/// Writes a Wavefront OBJ: a comment line with the counts, [`mtllib`], `v x y 0` per vertex in
/// `options.frame`, [`vt u v` per vertex], [`usemtl`], `f a b c` (1-based, corners in the frame's
/// order) per triangle. Readable by Blender and MeshLab. Numbers in shortest round-trip form (at
/// most 17 significant digits, exact).
/// @param V  #V by 2, finite. @param F  #F by 3 indices into V.
/// @throws InvalidInput for a non-finite coordinate, an index out of range or a `uv` that is
///   not #V by 2 and finite.
void write_obj(std::ostream& out, const Points2& V, const Triangles& F,
               const ObjOptions& options = {});

}  // namespace morphkit
