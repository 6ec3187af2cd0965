// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/posture/kinect_simulator.h"

#include <cmath>
#include <utility>

#include "core/geometry/pi.h"
#include "core/posture/random.h"
#include "core/posture/retarget.h"

namespace morphkit {
namespace {

// Facing away: the subject's right (shoulders + hips, left to right) points to camera -x, so
// the forward direction points away from the camera (+z).
bool facing_away(const Skeleton& s) {
  const Eigen::RowVector3d right = (s.row(8) - s.row(4)) + (s.row(16) - s.row(12));
  return right.x() < 0;
}

}  // namespace

KinectSimulation simulate_kinect(const std::vector<Skeleton>& mocap,
                                 const KinectSimulatorOptions& o) {
  Random random(o.seed);
  BoneLengths freq, phase;
  for (int j = 0; j < kJointCount; ++j) {
    freq[j] = random.uniform(0.05, 0.4);
    phase[j] = random.uniform(0, 2 * kPi);
  }
  KinectSimulation out;
  for (std::size_t f = 0; f < mocap.size(); ++f) {
    Skeleton k = mocap[f];
    JointStates state = JointStates::Constant(2);
    if (o.left_right_confusion && facing_away(k)) {
      for (auto [l, r] : kLeftRightBones) {
        k.row(l).swap(k.row(r));
        if (o.confusion_inferred) state[l] = state[r] = 1;
      }
      ++out.confused;
    }
    // A sinusoid of amplitude sqrt(2) * drift has standard deviation `drift`.
    BoneLengths lengths = bone_lengths(k);
    const double t = f / o.rate;
    for (int j = 1; j < kJointCount; ++j) {
      lengths[j] *= 1 + std::sqrt(2.0) * o.bone_drift * std::sin(2 * kPi * freq[j] * t + phase[j]);
    }
    k = retarget(k, lengths);
    const Eigen::RowVector3d spine = k.row(1);
    const double top = k.row(2).y(), bottom = k.row(0).y() - 0.1;
    for (int j = 0; j < kJointCount; ++j) {
      Eigen::RowVector3d p = k.row(j);
      // Behind the torso as seen from the camera at the origin: occluded, hence inferred.
      const bool behind = p.z() > spine.z() + 0.08 &&
                          std::abs(p.x() / p.z() - spine.x() / spine.z()) < 0.2 / spine.z() &&
                          p.y() < top && p.y() > bottom && j != 0 && j != 1 && j != 2;
      if (behind) {
        state[j] = 1;
        p.z() = spine.z() - o.occlusion_bias;
      }
      if (state[j] == 1) ++out.occluded;
      p -= o.surface_bias * p.normalized();
      const double noise = state[j] == 2           ? o.jitter
                           : o.inferred_jitter > 0 ? o.inferred_jitter
                                                   : 3 * o.jitter;
      for (int c = 0; c < 3; ++c) p[c] += noise * random.normal();
      k.row(j) = p;
    }
    out.skeletons.push_back(k);
    out.states.push_back(state);
  }
  return out;
}

}  // namespace morphkit
