// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/posture/posture_error.h"

#include "core/posture/posture_error_profile.h"

namespace morphkit {

double posture_error(const std::vector<Skeleton>& a, const std::vector<Skeleton>& b) {
  return posture_error_profile(a, b).overall;
}

}  // namespace morphkit
