// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/posture/retarget.h"

#include <cmath>
#include <string>

#include "core/errors.h"

namespace morphkit {

Skeleton retarget(const Skeleton& s, const BoneLengths& lengths) {
  Skeleton r;
  r.row(0) = s.row(0);
  for (int j = 1; j < kJointCount; ++j) {
    const int p = kJointParent[j];
    const Eigen::RowVector3d bone = s.row(j) - s.row(p);
    const double length = bone.norm();
    if (!(length >= 1e-9) || !(lengths[j] > 0) || !std::isfinite(lengths[j])) {
      throw InvalidInput("cannot retarget bone " + std::string(kJointNames[p]) + "-" +
                         std::string(kJointNames[j]) + ": zero or invalid length");
    }
    r.row(j) = r.row(p) + bone * (lengths[j] / length);
  }
  return r;
}

}  // namespace morphkit
