// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/posture/posture_error.h"

#include "core/errors.h"

namespace morphkit {

double posture_error(const std::vector<Skeleton>& a, const std::vector<Skeleton>& b) {
  if (a.size() != b.size() || a.empty()) {
    throw InvalidInput("posture_error: sequences must be non-empty and of equal length");
  }
  double sum = 0;
  for (std::size_t t = 0; t < a.size(); ++t) sum += (a[t] - b[t]).rowwise().norm().sum();
  return sum / (kJointCount * static_cast<double>(a.size()));
}

}  // namespace morphkit
