// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/posture/posture_error_profile.h"

#include "core/errors.h"

namespace morphkit {

PostureErrorProfile posture_error_profile(const std::vector<Skeleton>& a,
                                          const std::vector<Skeleton>& b) {
  if (a.size() != b.size() || a.empty()) {
    throw InvalidInput("posture error: sequences must be non-empty and of equal length (" +
                       std::to_string(a.size()) + " and " + std::to_string(b.size()) + " frames)");
  }
  PostureErrorProfile p;
  p.joints.setZero();
  const double n = static_cast<double>(a.size());
  for (std::size_t t = 0; t < a.size(); ++t) {
    const Eigen::Matrix<double, kJointCount, 1> d = (a[t] - b[t]).rowwise().norm();
    p.joints += d / n;
    p.frames.push_back(d.mean());
  }
  p.overall = p.joints.mean();
  for (std::size_t t = 0; t < a.size(); ++t) p.mean_offset += (a[t] - b[t]).colwise().mean() / n;
  for (std::size_t t = 0; t < a.size(); ++t) {
    p.without_mean_offset += ((a[t] - b[t]).rowwise() - p.mean_offset).rowwise().norm().mean() / n;
  }
  return p;
}

}  // namespace morphkit
