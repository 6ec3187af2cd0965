// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include "tools/common/log.h"
#include "tools/morph-render/args.h"

namespace morphkit::tools::morph_render {

/// morph-render --warp: the two images and their controls to the same frame sequences, contact
/// sheets and videos as the mesh path (docs/man/morph-render.md, WARPS), no mesh involved.
/// @return the exit code, 0.
int run_warp(const Args& a, const Log& log);

}  // namespace morphkit::tools::morph_render
