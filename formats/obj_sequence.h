// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <string>

#include "formats/json_morph_frames.h"
#include "formats/obj.h"

namespace morphkit {

/// Writes one Wavefront OBJ per frame (write_obj() with `options`) as DIR/frame_0000.obj,
/// DIR/frame_0001.obj, ... in frame order, each atomically; creates DIR (and its parents) when
/// missing. With a `texture` image (and `options.uv`): first DIR/morph.mtl naming it
/// (write_obj_material(), the path relative to DIR), and every frame says `mtllib morph.mtl`.
/// @throws OutputError if DIR cannot be created or a file cannot be written.
/// @throws InvalidInput as write_obj() does.
void write_obj_sequence(const std::string& dir, const MorphFrames& morph,
                        const ObjOptions& options = {}, const std::string& texture = "");

}  // namespace morphkit
