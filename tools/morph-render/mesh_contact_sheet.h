// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include "core/render/rgba_image.h"
#include "formats/json_morph_frames.h"
#include "tools/morph-render/args.h"
#include "tools/morph-render/render_setup.h"

namespace morphkit::tools::morph_render {

/// The --sheet of the mesh path: the frames of sheet_layout() rendered with the options of `s` at
/// --sheet-cell pixels wide (same aspect ratio), captioned "t = ...", with the title and the
/// colour legend of `s`.
RgbaImage mesh_contact_sheet(const Args& a, const Setup& s, const MorphFrames& m);

}  // namespace morphkit::tools::morph_render
