// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/render/image_covers_mesh.h"

#include <cmath>

namespace morphkit {

int first_vertex_outside_image(const Points2& mesh, int width, int height, double scale_x,
                               double scale_y) {
  constexpr double kSlack = 1e-6;  // pixels; rounding in the caller's scale
  for (Eigen::Index i = 0; i < mesh.rows(); ++i) {
    // Tested first: an ordered comparison with NaN traps under floating-point exceptions.
    if (!std::isfinite(mesh(i, 0)) || !std::isfinite(mesh(i, 1))) return static_cast<int>(i);
    const double u = (mesh(i, 0) + 0.5) * scale_x - 0.5, v = (mesh(i, 1) + 0.5) * scale_y - 0.5;
    if (!(u >= -0.5 - kSlack && u <= width - 0.5 + kSlack && v >= -0.5 - kSlack &&
          v <= height - 0.5 + kSlack)) {
      return static_cast<int>(i);
    }
  }
  return -1;
}

}  // namespace morphkit
