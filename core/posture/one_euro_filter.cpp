// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/posture/one_euro_filter.h"

#include <cmath>

#include "core/errors.h"
#include "core/geometry/pi.h"

namespace morphkit {
namespace {

// The smoothing factor of a first-order low-pass filter of cutoff `cutoff` Hz sampled at `rate`.
double alpha(double cutoff, double rate) { return 1 / (1 + rate / (2 * kPi * cutoff)); }

}  // namespace

OneEuroFilter::OneEuroFilter(const OneEuroFilterOptions& o) : options_(o) {
  // std::isfinite first: an ordered comparison with NaN raises FE_INVALID (trapped in tests).
  const bool ok = std::isfinite(o.rate) && std::isfinite(o.min_cutoff) && std::isfinite(o.beta) &&
                  std::isfinite(o.derivative_cutoff) && o.rate > 0 && o.min_cutoff > 0 &&
                  o.beta >= 0 && o.derivative_cutoff > 0;
  if (!ok) {
    throw InvalidInput(
        "one-euro filter: rate, minimum cutoff and derivative cutoff must be > 0, beta >= 0");
  }
}

Skeleton OneEuroFilter::filter(const Skeleton& raw, const JointStates& states) {
  Skeleton out;
  const double a_d = alpha(options_.derivative_cutoff, options_.rate);
  for (int j = 0; j < kJointCount; ++j) {
    const Eigen::RowVector3d x = raw.row(j);
    if (states[j] == 0 || !x.allFinite()) {
      live_[j] = false;
      out.row(j) = started_ ? Eigen::RowVector3d(output_.row(j)) : x;
      continue;
    }
    if (!live_[j]) {
      position_.row(j) = x;
      velocity_.row(j).setZero();
      live_[j] = true;
    } else {
      const Eigen::RowVector3d v = (x - position_.row(j)) * options_.rate;
      velocity_.row(j) = a_d * v + (1 - a_d) * velocity_.row(j);
      const double cutoff = options_.min_cutoff + options_.beta * velocity_.row(j).norm();
      const double a = alpha(cutoff, options_.rate);
      position_.row(j) = a * x + (1 - a) * position_.row(j);
    }
    out.row(j) = position_.row(j);
  }
  output_ = out;
  started_ = true;
  return out;
}

}  // namespace morphkit
