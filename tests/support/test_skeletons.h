// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Skeletons for the filter tests: a fixed figure moved along x, and Gaussian noise on it.
#include "core/posture/random.h"
#include "core/posture/skeleton.h"

namespace morphkit::test {

/// Joint j at (x + j, 0.1 j, 3) metres: a rigid figure 3 m from the camera, moved by x.
inline Skeleton shifted_skeleton(double x) {
  Skeleton s;
  for (int j = 0; j < kJointCount; ++j) s.row(j) << x + j, 0.1 * j, 3.0;
  return s;
}

/// `s` with independent Gaussian noise of std `sigma` (metres) on every coordinate.
inline Skeleton with_noise(Skeleton s, double sigma, Random& random) {
  for (int j = 0; j < kJointCount; ++j)
    for (int c = 0; c < 3; ++c) s(j, c) += sigma * random.normal();
  return s;
}

}  // namespace morphkit::test
