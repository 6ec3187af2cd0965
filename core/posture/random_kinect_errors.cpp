// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/posture/random_kinect_errors.h"

#include <cmath>

#include "core/errors.h"
#include "core/posture/random.h"

namespace morphkit {

KinectSimulatorOptions random_kinect_errors(std::uint64_t seed, const KinectErrorRanges& r) {
  for (const double* range :
       {r.jitter, r.bone_drift, r.surface_bias, r.occlusion_bias, r.inferred_jitter}) {
    if (!std::isfinite(range[0]) || !std::isfinite(range[1]) || range[0] < 0 ||
        range[0] > range[1]) {
      throw InvalidInput("Kinect error ranges must be finite, >= 0 and in order");
    }
  }
  const auto probability = [](double p) { return std::isfinite(p) && p >= 0 && p <= 1; };
  if (!probability(r.confusion_probability) || !probability(r.confusion_inferred_probability)) {
    throw InvalidInput("Kinect error probabilities must be in [0, 1]");
  }
  // Its own stream: the noise of simulate_kinect() uses `seed` too, for other draws.
  Random random(seed ^ 0x5DEECE66Dull);
  KinectSimulatorOptions o;
  o.jitter = random.uniform(r.jitter[0], r.jitter[1]);
  o.bone_drift = random.uniform(r.bone_drift[0], r.bone_drift[1]);
  o.surface_bias = random.uniform(r.surface_bias[0], r.surface_bias[1]);
  o.occlusion_bias = random.uniform(r.occlusion_bias[0], r.occlusion_bias[1]);
  o.inferred_jitter = random.uniform(r.inferred_jitter[0], r.inferred_jitter[1]);
  o.left_right_confusion = random.uniform() < r.confusion_probability;
  o.confusion_inferred = random.uniform() < r.confusion_inferred_probability;
  o.seed = seed;
  return o;
}

}  // namespace morphkit
