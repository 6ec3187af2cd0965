// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Control files of morph-render --warp: line segments (--lines) and points (--points).
#include <string>

#include "core/geometry/polygon.h"

namespace morphkit {

/// The controls of an image warp, in the pixels of each image (pixel centre (c, r) at (c, r)).
struct WarpControls {
  Points2 source;  ///< lines: 2S by 2, segment k from row 2k to row 2k + 1; points: #P by 2
  Points2 target;  ///< the same layout in the target image
};

enum class WarpControlKind { lines, points };

/// Reads `{"version": 1, "source": [...], "target": [...]}` (docs/formats.md): for lines every
/// entry is a directed segment [[x0, y0], [x1, y1]], for points a point [x, y]. `path` "-" is
/// stdin. Counts are not compared here: core/warp rejects mismatched ones (exit code 3 too).
/// @throws FormatError naming the file and JSON path for malformed JSON or entries.
WarpControls read_warp_controls(const std::string& path, WarpControlKind kind);

}  // namespace morphkit
