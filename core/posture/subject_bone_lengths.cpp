// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/posture/subject_bone_lengths.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/errors.h"
#include "core/posture/median.h"

namespace morphkit {

SubjectBoneLengths::SubjectBoneLengths(const BoneLengths& reference, double correlation_frames,
                                       double drift, double size_tolerance)
    : reference_(reference),
      correlation_frames_(correlation_frames),
      drift_(drift),
      size_tolerance_(size_tolerance) {
  for (int j = 1; j < kJointCount; ++j) {
    if (!std::isfinite(reference[j]) || reference[j] <= 0) {
      throw InvalidInput("subject bone lengths: a reference bone is not > 0");
    }
  }
  if (!std::isfinite(correlation_frames) || !std::isfinite(drift) ||
      !std::isfinite(size_tolerance) || correlation_frames < 1 || drift < 0 || size_tolerance < 0) {
    throw InvalidInput(
        "subject bone lengths: correlation frames must be >= 1, drift and size tolerance >= 0");
  }
  reference_[0] = 0;
}

void SubjectBoneLengths::add(const BoneLengths& lengths,
                             const Eigen::Matrix<bool, kJointCount, 1>& tracked,
                             const Eigen::Matrix<bool, kJointCount, 1>& inferred) {
  for (int j = 1; j < kJointCount; ++j) {
    if (!std::isfinite(lengths[j]) || lengths[j] <= 0) continue;
    if (tracked[j]) {
      tracked_.add(j, lengths[j]);
    } else if (inferred[j]) {
      inferred_.add(j, lengths[j]);
    }
  }
}

SubjectBoneLengths::Moments SubjectBoneLengths::used() const {
  Moments m = tracked_;
  for (int j = 1; j < kJointCount; ++j) {
    if (m.count[j] < 2) {
      m.count[j] = inferred_.count[j], m.sum[j] = inferred_.sum[j], m.sum2[j] = inferred_.sum2[j];
    }
  }
  return m;
}

double SubjectBoneLengths::scale() const {
  const Moments m = used();
  std::vector<double> ratios;
  for (int j = 1; j < kJointCount; ++j) {
    if (m.count[j] > 0) ratios.push_back(m.sum[j] / m.count[j] / reference_[j]);
  }
  return ratios.empty() ? 1.0 : median(ratios);
}

BoneLengths SubjectBoneLengths::estimate() const {
  const Moments m = used();
  const BoneLengths &count = m.count, &sum = m.sum, &sum2 = m.sum2;
  // The relative squared errors of the bone means, then the size s, shrunk toward 1 alike.
  BoneLengths mean = reference_, error2 = BoneLengths::Zero();
  double scale_error2 = 0;
  int seen = 0;
  for (int j = 1; j < kJointCount; ++j) {
    const double n = count[j];
    if (n < 2) continue;
    mean[j] = sum[j] / n;
    const double variance = std::max(sum2[j] / n - mean[j] * mean[j], 0.0) * n / (n - 1);
    // Over a short stretch a slow drift looks like precision: at least the typical drift.
    const double relative = std::max(variance / (mean[j] * mean[j]), drift_ * drift_);
    error2[j] = relative / std::max(1.0, n / correlation_frames_);
    scale_error2 += error2[j];
    ++seen;
  }
  if (seen == 0) return reference_;
  // The bones drift independently: the pooled size has about 1 / seen of their mean error; and
  // a size within `size_tolerance` of the reference's counts as the reference's (a Kinect's
  // lengths are biased by a few per cent against mocap's, say by its surface bias).
  scale_error2 = std::max(scale_error2 / (static_cast<double>(seen) * seen),
                          size_tolerance_ * size_tolerance_);
  // One number, so shrunk harder than the bones (whose tau^2 pools them all): by
  // max(0, 1 - 4 e^2 / ds^2), nothing until the size stands two errors away from the reference.
  const double ds = scale() - 1;
  const double s = 1 + (ds != 0 ? std::max(0.0, 1 - 4 * scale_error2 / (ds * ds)) * ds : 0.0);
  const BoneLengths prior = s * reference_;
  double tau2 = 0;
  for (int j = 1; j < kJointCount; ++j) {
    if (count[j] < 2) continue;
    const double d = mean[j] / prior[j] - 1;
    tau2 += d * d - error2[j];
  }
  tau2 = std::max(tau2 / seen, 0.0);
  BoneLengths l = prior;
  if (tau2 > 0) {
    for (int j = 1; j < kJointCount; ++j) {
      if (count[j] >= 2) l[j] = prior[j] + tau2 / (tau2 + error2[j]) * (mean[j] - prior[j]);
    }
  }
  return l;
}

}  // namespace morphkit
