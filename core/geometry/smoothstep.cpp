// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/geometry/smoothstep.h"

#include <algorithm>

namespace morphkit {

double smoothstep(double x) {
  x = std::clamp(x, 0.0, 1.0);
  return x * x * (3.0 - 2.0 * x);
}

}  // namespace morphkit
