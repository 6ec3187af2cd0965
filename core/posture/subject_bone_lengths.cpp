// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/posture/subject_bone_lengths.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/errors.h"
#include "core/posture/median.h"

namespace morphkit {
namespace {

// The part of the body of bone j (the bone ending at joint j): 0 torso, head, shoulders and
// hips; 1 arms and hands; 2 legs and feet.
constexpr int kBodyParts = 3;
constexpr int kBodyPart[kJointCount] = {0, 0, 0, 0, 0, 1, 1, 1, 0, 1, 1, 1, 0, 2, 2, 2, 0, 2, 2, 2};

}  // namespace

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
  // The relative squared errors of the bone means, then the size s_p of each part of the body,
  // shrunk toward 1 alike.
  BoneLengths mean = reference_, error2 = BoneLengths::Zero();
  double scale_error2[kBodyParts] = {};
  std::vector<double> ratios[kBodyParts];
  for (int j = 1; j < kJointCount; ++j) {
    const double n = count[j];
    if (n < 2) continue;
    mean[j] = sum[j] / n;
    const double variance = std::max(sum2[j] / n - mean[j] * mean[j], 0.0) * n / (n - 1);
    // Over a short stretch a slow drift looks like precision: at least the typical drift.
    const double relative = std::max(variance / (mean[j] * mean[j]), drift_ * drift_);
    error2[j] = relative / std::max(1.0, n / correlation_frames_);
    scale_error2[kBodyPart[j]] += error2[j];
    ratios[kBodyPart[j]].push_back(mean[j] / reference_[j]);
  }
  // The overall size s, the median of all bones' ratios: the bones drift independently, so the
  // pooled size has about 1 / seen of their mean error; and a size within `size_tolerance` of
  // the reference's counts as the reference's (a Kinect's lengths are biased by a few per cent
  // against mocap's, say by its surface bias). One number, so shrunk harder than the bones
  // (whose tau^2 pools them): by max(0, 1 - 4 e^2 / ds^2), nothing until the size stands two
  // errors away from the reference.
  const auto shrunk = [](double ds, double e2) {
    return ds != 0 ? std::max(0.0, 1 - 4 * e2 / (ds * ds)) * ds : 0.0;
  };
  std::vector<double> all;
  double all_error2 = 0;
  for (int p = 0; p < kBodyParts; ++p) {
    all.insert(all.end(), ratios[p].begin(), ratios[p].end());
    all_error2 += scale_error2[p];
  }
  if (all.empty()) return reference_;
  const double seen = static_cast<double>(all.size());
  const double s = 1 + shrunk(median(all) - 1, std::max(all_error2 / (seen * seen),
                                                        size_tolerance_ * size_tolerance_));
  // Then the arms' and the legs' own sizes s_p relative to s, shrunk toward s alike (a subject's
  // limbs may be longer than the reference's while its torso is not, and one size would put the
  // difference into every part; the torso's bones differ too much between sources, shoulder
  // and hip widths with the joint placement, to share a size), and tau_p^2 of each part's bones
  // around s_p l_ref.
  double size[kBodyParts], tau2[kBodyParts];
  for (int p = 0; p < kBodyParts; ++p) {
    size[p] = s, tau2[p] = 0;
    const double n = static_cast<double>(ratios[p].size());
    if (p != 0 && n > 0)
      size[p] *= 1 + shrunk(median(ratios[p]) / s - 1, scale_error2[p] / (n * n));
  }
  BoneLengths prior = reference_;
  for (int j = 1; j < kJointCount; ++j) {
    prior[j] *= size[kBodyPart[j]];
    if (count[j] < 2) continue;
    const double d = mean[j] / prior[j] - 1;
    tau2[kBodyPart[j]] += d * d - error2[j];
  }
  BoneLengths l = prior;
  for (int j = 1; j < kJointCount; ++j) {
    const int p = kBodyPart[j];
    const double t2 = std::max(tau2[p] / std::max<double>(ratios[p].size(), 1), 0.0);
    if (count[j] >= 2 && t2 > 0) l[j] = prior[j] + t2 / (t2 + error2[j]) * (mean[j] - prior[j]);
  }
  return l;
}

}  // namespace morphkit
