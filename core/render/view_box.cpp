// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/render/view_box.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/errors.h"

namespace morphkit {

ViewBox fit_view_box(const std::vector<const Points2*>& frames, int width, int height,
                     double margin) {
  if (width <= 0 || height <= 0) throw InvalidInput("fit_view_box: picture size must be positive");
  if (std::isnan(margin) || margin < 0)
    throw InvalidInput("fit_view_box: margin must not be negative");
  double lo_x = std::numeric_limits<double>::infinity(), lo_y = lo_x, hi_x = -lo_x, hi_y = -lo_x;
  for (const Points2* p : frames) {
    if (!p || p->rows() == 0) continue;
    if (!p->allFinite()) throw InvalidInput("fit_view_box: a coordinate is not finite");
    lo_x = std::min(lo_x, p->col(0).minCoeff()), hi_x = std::max(hi_x, p->col(0).maxCoeff());
    lo_y = std::min(lo_y, p->col(1).minCoeff()), hi_y = std::max(hi_y, p->col(1).maxCoeff());
  }
  if (!(lo_x <= hi_x)) throw InvalidInput("fit_view_box: no point to fit");
  const double aspect = static_cast<double>(width) / height;
  double w = hi_x - lo_x, h = hi_y - lo_y;
  if (w <= 0 && h <= 0) w = h = 1;  // a single point: any scale shows it
  if (w < h * aspect)
    w = h * aspect;
  else
    h = w / aspect;
  w *= 1 + 2 * margin, h *= 1 + 2 * margin;  // same factor on both sides keeps the aspect
  const double cx = (lo_x + hi_x) / 2, cy = (lo_y + hi_y) / 2;
  return {cx - w / 2, cy - h / 2, cx + w / 2, cy + h / 2};
}

}  // namespace morphkit
