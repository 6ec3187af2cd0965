// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/posture/median.h"

#include <algorithm>
#include <cstddef>

namespace morphkit {

double median(std::vector<double> values) {
  if (values.empty()) return 0;
  const auto mid = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
  std::nth_element(values.begin(), mid, values.end());
  return *mid;
}

}  // namespace morphkit
