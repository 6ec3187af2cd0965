// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/posture/retarget.h"

#include <cmath>
#include <cstdio>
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
    // isfinite first: an ordered comparison with NaN raises FE_INVALID (a trap in test runs).
    const bool valid_bone = std::isfinite(length) && length >= 1e-9;
    if (!valid_bone || !std::isfinite(lengths[j]) || !(lengths[j] > 0)) {
      const std::string bone_name =
          "cannot retarget bone " + std::string(kJointNames[p]) + "-" + std::string(kJointNames[j]);
      if (!std::isfinite(length)) throw InvalidInput(bone_name + ": a joint is not finite");
      if (!valid_bone) {
        throw InvalidInput(bone_name + ": it has zero length (below 1e-9 m), so no direction");
      }
      char value[32];
      std::snprintf(value, sizeof value, "%g", lengths[j]);
      throw InvalidInput(bone_name + ": target length " + value + " is not positive and finite");
    }
    r.row(j) = r.row(p) + bone * (lengths[j] / length);
  }
  return r;
}

}  // namespace morphkit
