// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/posture/skeleton_plausibility.h"

#include <cmath>
#include <string>

#include "core/errors.h"

namespace morphkit {
namespace {

bool finite(const Skeleton& s, int j) { return s.row(j).allFinite(); }

bool bone_finite(const Skeleton& s, int j) { return finite(s, j) && finite(s, kJointParent[j]); }

}  // namespace

SkeletonPlausibility skeleton_plausibility(const std::vector<Skeleton>& s,
                                           const std::vector<Skeleton>* raw) {
  if (s.empty()) throw InvalidInput("plausibility: no frames");
  if (raw && raw->size() != s.size()) {
    throw InvalidInput("plausibility: " + std::to_string(s.size()) + " frames against " +
                       std::to_string(raw->size()) + " raw frames");
  }
  SkeletonPlausibility p;
  p.frames = static_cast<int>(s.size());
  // Welford's running mean and sum of squared deviations per bone (no cancellation for a rigid
  // body).
  BoneLengths mean = BoneLengths::Zero(), m2 = BoneLengths::Zero(), count = BoneLengths::Zero();
  std::array<double, kLeftRightBones.size()> asym{}, asym_count{};
  double jitter = 0, jitter_count = 0, displacement = 0, displacement_count = 0;
  for (std::size_t t = 0; t < s.size(); ++t) {
    const Skeleton& f = s[t];
    const BoneLengths l = bone_lengths(f);
    for (int j = 1; j < kJointCount; ++j) {
      if (!bone_finite(f, j)) continue;
      count[j] += 1;
      const double delta = l[j] - mean[j];
      mean[j] += delta / count[j];
      m2[j] += delta * (l[j] - mean[j]);
    }
    for (std::size_t k = 0; k < kLeftRightBones.size(); ++k) {
      const auto [a, b] = kLeftRightBones[k];
      if (!bone_finite(f, a) || !bone_finite(f, b) || !(l[a] + l[b] > 0)) continue;
      asym[k] += std::abs(l[a] - l[b]) / ((l[a] + l[b]) / 2), asym_count[k] += 1;
    }
    for (int j = 0; j < kJointCount; ++j) {
      if (t >= 1 && t + 1 < s.size() && finite(s[t - 1], j) && finite(f, j) &&
          finite(s[t + 1], j)) {
        jitter += (s[t + 1].row(j) - 2 * f.row(j) + s[t - 1].row(j)).norm(), jitter_count += 1;
      }
      if (raw && finite(f, j) && finite((*raw)[t], j)) {
        displacement += (f.row(j) - (*raw)[t].row(j)).norm(), displacement_count += 1;
      }
    }
  }
  for (int j = 1; j < kJointCount; ++j) {
    if (count[j] < 1 || !(mean[j] > 0)) continue;
    p.bone_variation[j] = std::sqrt(m2[j] / count[j]) / mean[j];
  }
  p.mean_bone_variation = p.bone_variation.sum() / (kJointCount - 1);
  for (std::size_t k = 0; k < asym.size(); ++k) {
    p.asymmetry[k] = asym_count[k] > 0 ? asym[k] / asym_count[k] : 0.0;
    p.mean_asymmetry += p.asymmetry[k] / asym.size();
  }
  p.jitter = jitter_count > 0 ? jitter / jitter_count : 0.0;
  p.displacement = displacement_count > 0 ? displacement / displacement_count : 0.0;
  return p;
}

}  // namespace morphkit
