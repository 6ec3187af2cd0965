// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// ct-triangulate --obj: the source and target meshes as Wavefront OBJ files, textured with
/// --source-image and --target-image.
#include "core/triangulation/compatible_triangulation.h"
#include "tools/ct-triangulate/args.h"

namespace morphkit::tools::ct_triangulate {

/// Writes PREFIX_source.obj and PREFIX_target.obj (PREFIXsource.obj, ... when PREFIX ends in
/// "/"), y up for silhouette meshes (`pixel_mesh`) unless --pixel-frame (mesh_file_frame()). A
/// side with a texture also gets `vt` in its pixel frame (--image-frame, default the image's
/// size) and PREFIX_<side>.mtl naming the image. Textures are read before anything is written.
/// @throws FormatError for a texture that cannot be read or does not cover its mesh,
///   OutputError for a file that cannot be written.
void write_obj_pair(const Args& a, const CompatibleMesh& mesh, bool pixel_mesh);

}  // namespace morphkit::tools::ct_triangulate
