// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// glTF 2.0 export of a morph: the source mesh with one morph target per frame, animated.
#include <string>

#include "formats/json_morph_frames.h"

namespace morphkit {

/// How write_gltf_morph() lays out the file.
struct GltfMorphOptions {
  /// Seconds between consecutive frames in the animation. Default 1/24.
  double seconds_per_frame = 1.0 / 24.0;
  /// true: the coordinates are in a y-down image frame (silhouettes); y is negated and each
  /// triangle's winding reversed so the shape stands upright and faces +z. Default false.
  bool y_down = false;
  /// Size in pixels of the source image the mesh was traced from; 0 (default): unknown, and the
  /// UVs map the source bounding box onto [0, 1]^2 instead.
  int image_width = 0, image_height = 0;
};

/// Writes `morph` as glTF 2.0 to `path`: ".glb" binary, anything else (".gltf") JSON with the
/// buffer embedded as base64. One node, one triangle primitive: POSITION = source vertices
/// (z = 0), TEXCOORD_0 = the source position in the source image (u = x / width, v = y / height,
/// glTF's top-left origin), one morph target per frame (POSITION displacement frame - source)
/// and one animation that plays the frames in order: LINEAR weights, frame i at
/// i * seconds_per_frame with weight 1 on target i. Units are the mesh's. Written atomically.
/// @throws InvalidInput if there are no frames or triangles, or counts do not match.
/// @throws OutputError if the file cannot be written.
void write_gltf_morph(const std::string& path, const MorphFrames& morph,
                      const GltfMorphOptions& options = {});

}  // namespace morphkit
