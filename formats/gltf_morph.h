// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// glTF 2.0 export of a morph: the source mesh with one morph target per frame, animated, and
/// optionally textured with the source and target images and their cross-dissolve.
#include <string>

#include "core/render/rgba_image.h"
#include "formats/json_morph_frames.h"
#include "formats/mesh_file_frame.h"

namespace morphkit {

/// One side's texture: the image and the mesh's pixel frame that it covers.
struct GltfTexture {
  const RgbaImage* image = nullptr;  ///< embedded as PNG (8-bit RGBA); null (default): none
  /// The pixel frame of the side's mesh, in pixels, onto which the image is scaled: UVs are
  /// texture_coordinates() in it. 0 (default): unknown, and the UVs map the source bounding box
  /// onto [0, 1]^2 instead (allowed only without an image).
  int frame_width = 0, frame_height = 0;
};

/// How write_gltf_morph() lays out the file.
struct GltfMorphOptions {
  /// Seconds between consecutive frames in the animation. Default 1/24.
  double seconds_per_frame = 1.0 / 24.0;
  /// Which way up (mesh_file_frame()); a silhouette mesh is flipped to stand upright and face +z.
  MeshFileFrame frame;
  GltfTexture source;  ///< the source image (TEXCOORD_0 from the source vertices)
  GltfTexture target;  ///< the target image (from the target vertices); see write_gltf_morph()
};

/// Writes `morph` as glTF 2.0 to `path`: ".glb" binary, anything else (".gltf") JSON with the
/// buffer embedded as base64. One node "morph", one mesh "morph" whose triangle primitive has
/// POSITION = source vertices (z = 0), TEXCOORD_0 (see GltfTexture), one morph target per frame
/// (POSITION displacement frame - source; extras.targetNames "t=<t>", extras.frame_times the
/// frames' t) and one animation "morph" that plays the frames in order: LINEAR weights, frame i
/// at i * seconds_per_frame with weight 1 on target i.
///
/// Textures (KHR_materials_unlit, so that viewers show the image's colours): one image gives the
/// primitive its base colour, UVs from that side's vertices. Both images: a second primitive, the
/// target layer, 1e-3 of the source's size in front (+z) with the same morph targets, the target
/// image and alphaMode BLEND; its COLOR_0 is (1, 1, 1, 0) and every morph target adds
/// (0, 0, 0, t), so at frame i its opacity is frame i's t and a viewer that morphs COLOR_0
/// (three.js) shows (1 - t) source + t target, morph-render's cross-dissolve. Units are the
/// mesh's. Written atomically.
/// @throws InvalidInput if there are no frames or triangles, counts do not match, or an image has
///   no pixel frame.
/// @throws OutputError if the file cannot be written.
void write_gltf_morph(const std::string& path, const MorphFrames& morph,
                      const GltfMorphOptions& options = {});

}  // namespace morphkit
