// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include "core/posture/skeleton.h"

namespace morphkit {

/// The one-euro filter of Casiez, Roussel and Vogel (CHI 2012), per joint on 3D positions.
struct OneEuroFilterOptions {
  double rate = 30;                ///< frames per second of the stream (Kinect v1: 30)
  double min_cutoff = 1.0;         ///< f_cmin, Hz: the cutoff of a joint at rest
  double beta = 1.0;               ///< cutoff increase per m/s of the joint's filtered speed, Hz
  double derivative_cutoff = 1.0;  ///< f_d, Hz: the cutoff of the speed estimate
};

/// Low-pass filters each joint with an exponential smoothing factor alpha = 1 / (1 + tau rate),
/// tau = 1 / (2 pi f_c), whose cutoff f_c = min_cutoff + beta |v| rises with the joint's speed v
/// (itself smoothed with derivative_cutoff): little lag when it moves fast, little jitter at
/// rest. The speed is the norm of the 3D velocity, so the three coordinates share one cutoff. A
/// not-tracked joint (state 0 or a non-finite coordinate) restarts its filter and is written as
/// the previous output (or as given on a first frame).
class OneEuroFilter {
public:
  /// @throws InvalidInput if an option is not finite or not > 0 (beta >= 0).
  explicit OneEuroFilter(const OneEuroFilterOptions& options = {});

  /// The filtered next frame (camera space, metres).
  Skeleton filter(const Skeleton& raw, const JointStates& states);

private:
  OneEuroFilterOptions options_;
  Skeleton position_ = Skeleton::Zero(), velocity_ = Skeleton::Zero();
  Skeleton output_ = Skeleton::Zero();
  Eigen::Matrix<bool, kJointCount, 1> live_ = Eigen::Matrix<bool, kJointCount, 1>::Zero();
  bool started_ = false;
};

}  // namespace morphkit
