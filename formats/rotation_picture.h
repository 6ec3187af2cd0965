// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <string>

#include "formats/json_morph_frames.h"

namespace morphkit {

/// How write_rotation_picture() draws a morph.
struct RotationPictureOptions {
  int panels = 5;        ///< frames shown, picked evenly from the list (2..32). Default 5.
  int panel_size = 320;  ///< each panel is panel_size square (64..4096). Default 320.
  bool y_down = false;   ///< true: y grows downwards (image pixel frame). Default false.
};

/// Writes a PNG strip of `panels` frames side by side, all in one common frame of reference,
/// every triangle filled by its rotation angle at that frame (thesis Fig. 4.5): counter-clockwise
/// red, clockwise blue, light grey for none (colormap()'s diverging scale), full colour at the
/// largest |angle| of the whole morph (given in the caption, degrees); triangles inverted in that
/// frame are black. Frames without rotations are drawn grey. Atomic. @throws InvalidInput for no
/// frames, bad option values or mismatched counts. @throws OutputError if it cannot be written.
void write_rotation_picture(const std::string& path, const MorphFrames& morph,
                            const RotationPictureOptions& options = {});

}  // namespace morphkit
