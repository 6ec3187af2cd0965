// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/refinement/angles_improve.h"

#include <algorithm>
#include <cstddef>

namespace morphkit {

bool angles_improve(std::vector<double> after, std::vector<double> before) {
  std::sort(after.begin(), after.end());
  std::sort(before.begin(), before.end());
  if (after.empty() || after.size() != before.size() || after[0] < before[0]) return false;
  for (std::size_t i = 0; i < after.size(); ++i) {
    if (after[i] > before[i] + kAngleTie) return true;
    if (after[i] < before[i] - kAngleTie) return false;
  }
  return false;
}

}  // namespace morphkit
