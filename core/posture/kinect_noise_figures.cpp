// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/posture/kinect_noise_figures.h"

#include <algorithm>
#include <cmath>

#include "core/errors.h"
#include "core/posture/median.h"

namespace morphkit {

KinectNoiseFigures kinect_noise_figures(const std::vector<std::vector<Skeleton>>& sequences) {
  KinectNoiseFigures r;
  std::vector<std::vector<double>> second(kJointCount * 3);
  std::vector<double> cv_sum(kJointCount, 0);
  for (const std::vector<Skeleton>& seq : sequences) {
    if (seq.size() < 3) continue;
    ++r.sequences;
    r.frames += static_cast<int>(seq.size());
    for (std::size_t t = 1; t + 1 < seq.size(); ++t) {
      const Skeleton d = seq[t + 1] - 2 * seq[t] + seq[t - 1];
      for (int j = 0; j < kJointCount; ++j)
        for (int c = 0; c < 3; ++c) second[3 * j + c].push_back(std::abs(d(j, c)));
    }
    for (int j = 1; j < kJointCount; ++j) {
      double sum = 0, sum2 = 0;
      for (const Skeleton& s : seq) {
        const double l = (s.row(j) - s.row(kJointParent[j])).norm();
        sum += l, sum2 += l * l;
      }
      const double mean = sum / seq.size();
      const double var = std::max(sum2 / seq.size() - mean * mean, 0.0);
      cv_sum[j] += mean > 0 ? std::sqrt(var) / mean : 0;
    }
  }
  if (r.sequences == 0) throw InvalidInput("no Kinect sequence with at least 3 frames");
  std::vector<double> per_axis, cv;
  for (const auto& s : second) per_axis.push_back(median(s) * 1.4826 / std::sqrt(6.0));
  for (int j = 1; j < kJointCount; ++j) cv.push_back(cv_sum[j] / r.sequences);
  r.jitter = median(per_axis);
  r.bone_drift = median(cv);
  return r;
}

}  // namespace morphkit
