// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// arap-interp's mesh files: --gltf and --obj-sequence, with the textures of --source-image and
/// --target-image.
#include "formats/json_compatible_mesh.h"
#include "formats/json_morph_frames.h"
#include "tools/arap-interp/args.h"

namespace morphkit::tools::arap_interp {

/// Writes the glTF and OBJ files `a` asks for. Both stand y up (mesh_file_frame(); OBJ files keep
/// the pixel frame with --pixel-frame) when the mesh was traced from silhouettes (`provenance`
/// records a source image). Without textures the glTF's UVs use the recorded source image size.
/// @throws FormatError for a texture that cannot be read or does not cover its mesh,
///   OutputError for a file that cannot be written.
void write_mesh_files(const Args& a, const MorphFrames& morph, const MeshProvenance& provenance);

}  // namespace morphkit::tools::arap_interp
