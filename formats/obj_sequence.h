// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <string>

#include "formats/json_morph_frames.h"

namespace morphkit {

/// Writes one Wavefront OBJ per frame (write_obj()) as DIR/frame_0000.obj, DIR/frame_0001.obj, ...
/// in frame order, each atomically; creates DIR (and its parents) when missing.
/// @throws OutputError if DIR cannot be created or a file cannot be written.
/// @throws InvalidInput as write_obj() does.
void write_obj_sequence(const std::string& dir, const MorphFrames& morph);

}  // namespace morphkit
