// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The one place that decides which way up a mesh file stands (OBJ, glTF).
#include <array>

namespace morphkit {

/// How a mesh file places the mesh plane: x as stored, y negated when `flip_y`, z = 0. A flipped
/// triangle is written with its corners in reverse order, so that it still faces +z.
struct MeshFileFrame {
  bool flip_y = false;  ///< Default false: coordinates as stored.

  /// The file's y of a mesh point with y coordinate `mesh_y`.
  double y(double mesh_y) const;
  /// The order in which a triangle's corners are written: {0, 1, 2}, or {0, 2, 1} when flipped.
  std::array<int, 3> corners() const;
};

/// The frame of every mesh file morphkit writes: y up. A mesh in an image's y-down pixel frame
/// (`pixel_mesh`: traced from silhouettes, so the mesh records a source image) is flipped, unless
/// `keep_pixels` (OBJ files for scripts that want the pixel coordinates); other meshes are
/// written as stored. glTF is always y up (glTF 2.0 spec, "Coordinate System and Units").
MeshFileFrame mesh_file_frame(bool pixel_mesh, bool keep_pixels = false);

}  // namespace morphkit
