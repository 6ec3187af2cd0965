// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/posture/holt_filter.h"

#include <cmath>

#include "core/errors.h"

namespace morphkit {

HoltFilter::HoltFilter(const HoltFilterOptions& o) : options_(o) {
  // std::isfinite first: an ordered comparison with NaN raises FE_INVALID (trapped in tests).
  const bool ok = std::isfinite(o.smoothing) && std::isfinite(o.correction) &&
                  std::isfinite(o.prediction) && std::isfinite(o.jitter_radius) &&
                  std::isfinite(o.max_deviation) && o.smoothing >= 0 && o.smoothing < 1 &&
                  o.correction >= 0 && o.correction <= 1 && o.prediction >= 0 &&
                  o.jitter_radius > 0 && o.max_deviation > 0;
  if (!ok) {
    throw InvalidInput(
        "Holt filter: smoothing must be in [0, 1), correction in [0, 1], prediction >= 0 and "
        "both radii > 0");
  }
}

Skeleton HoltFilter::filter(const Skeleton& raw, const JointStates& states) {
  Skeleton out;
  for (int j = 0; j < kJointCount; ++j) {
    const Eigen::RowVector3d x = raw.row(j);
    if (states[j] == 0 || !x.allFinite()) {
      count_[j] = 0;
      out.row(j) = started_ ? Eigen::RowVector3d(output_.row(j)) : x;
      continue;
    }
    const double scale = states[j] == 1 ? 2.0 : 1.0;
    const double jitter = scale * options_.jitter_radius;
    const double deviation = scale * options_.max_deviation;
    const Eigen::RowVector3d last = filtered_.row(j), last_trend = trend_.row(j);
    Eigen::RowVector3d f, trend;
    if (count_[j] == 0) {
      f = x;
      trend.setZero();
    } else if (count_[j] == 1) {
      f = 0.5 * (x + Eigen::RowVector3d(raw_.row(j)));
      trend = options_.correction * (f - last) + (1 - options_.correction) * last_trend;
    } else {
      const double d = (x - last).norm();
      f = d <= jitter ? Eigen::RowVector3d(x * (d / jitter) + last * (1 - d / jitter)) : x;
      f = (1 - options_.smoothing) * f + options_.smoothing * (last + last_trend);
      trend = options_.correction * (f - last) + (1 - options_.correction) * last_trend;
    }
    if (count_[j] < 2) ++count_[j];
    Eigen::RowVector3d predicted = f + options_.prediction * trend;
    const double d = (predicted - x).norm();
    if (d > deviation) predicted = predicted * (deviation / d) + x * (1 - deviation / d);
    filtered_.row(j) = f;
    trend_.row(j) = trend;
    raw_.row(j) = x;
    out.row(j) = predicted;
  }
  output_ = out;
  started_ = true;
  return out;
}

}  // namespace morphkit
