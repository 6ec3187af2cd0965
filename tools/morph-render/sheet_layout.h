// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <vector>

#include "tools/morph-render/args.h"

namespace morphkit::tools::morph_render {

/// Which of `n` frames the --sheet shows and in how many columns.
struct SheetLayout {
  std::vector<int> frames;  ///< min(--sheet-frames, n) frame indices, picked evenly, first and last
  int columns = 1;          ///< --sheet-columns, default ceil(sqrt(frames.size()))
};

/// @param n  number of frames, at least 1.
SheetLayout sheet_layout(const Args& a, int n);

}  // namespace morphkit::tools::morph_render
