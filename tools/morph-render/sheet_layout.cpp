// SPDX-License-Identifier: GPL-3.0-or-later
#include "tools/morph-render/sheet_layout.h"

#include <algorithm>
#include <cmath>

namespace morphkit::tools::morph_render {

SheetLayout sheet_layout(const Args& a, int n) {
  SheetLayout layout;
  const int k = std::min(a.sheet_frames, n);
  for (int j = 0; j < k; ++j) {
    layout.frames.push_back(k == 1 ? 0 : static_cast<int>(std::lround(j * (n - 1.0) / (k - 1))));
  }
  layout.columns = a.sheet_columns ? a.sheet_columns : static_cast<int>(std::ceil(std::sqrt(k)));
  return layout;
}

}  // namespace morphkit::tools::morph_render
