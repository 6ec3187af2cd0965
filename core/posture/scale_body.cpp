// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/posture/scale_body.h"

#include <algorithm>
#include <cmath>

#include "core/errors.h"
#include "core/posture/retarget.h"

namespace morphkit {
namespace {

bool is_arm(int j) { return (j >= 5 && j <= 7) || (j >= 9 && j <= 11); }
bool is_leg(int j) { return (j >= 13 && j <= 15) || j >= 17; }

double lower_foot(const Skeleton& s) { return std::min(s(15, 1), s(19, 1)); }

}  // namespace

std::vector<Skeleton> scale_body(const std::vector<Skeleton>& frames, const BodyScale& scale) {
  for (double f : {scale.overall, scale.arms, scale.legs}) {
    if (!std::isfinite(f) || f <= 0 || f > 10) {
      throw InvalidInput("body scale factors must be in (0, 10]");
    }
  }
  BoneLengths factor = BoneLengths::Constant(scale.overall);
  for (int j = 1; j < kJointCount; ++j) {
    if (is_arm(j)) factor[j] *= scale.arms;
    if (is_leg(j)) factor[j] *= scale.legs;
  }
  std::vector<Skeleton> out;
  out.reserve(frames.size());
  for (const Skeleton& s : frames) {
    out.push_back(retarget(s, bone_lengths(s).cwiseProduct(factor)));
  }
  if (!out.empty()) {
    const double shift = lower_foot(frames[0]) - lower_foot(out[0]);
    for (Skeleton& s : out) s.col(1).array() += shift;
  }
  return out;
}

}  // namespace morphkit
