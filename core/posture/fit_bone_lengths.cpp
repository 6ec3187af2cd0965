// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/posture/fit_bone_lengths.h"

#include <cmath>

#include "core/errors.h"

namespace morphkit {

Skeleton fit_bone_lengths(const Skeleton& s, const BoneLengths& lengths, int iterations) {
  if (iterations < 1) throw InvalidInput("fit bone lengths: iterations must be >= 1");
  for (int j = 1; j < kJointCount; ++j) {
    if (!std::isfinite(lengths[j]) || lengths[j] <= 0) {
      throw InvalidInput("fit bone lengths: bone lengths must be > 0");
    }
  }
  Skeleton p = s;
  for (int it = 0; it < iterations; ++it) {
    for (int j = 1; j < kJointCount; ++j) {
      const int parent = kJointParent[j];
      const Eigen::RowVector3d d = p.row(j) - p.row(parent);
      const double length = d.norm();
      if (!(length > 1e-9)) continue;  // no direction to stretch along
      const Eigen::RowVector3d half = 0.5 * (length - lengths[j]) / length * d;
      p.row(parent) += half;
      p.row(j) -= half;
    }
  }
  return p;
}

BoneLengths symmetric_bone_lengths(const BoneLengths& lengths) {
  BoneLengths l = lengths;
  for (auto [a, b] : kLeftRightBones) l[a] = l[b] = 0.5 * (lengths[a] + lengths[b]);
  return l;
}

}  // namespace morphkit
