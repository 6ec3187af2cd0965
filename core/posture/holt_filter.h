// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include "core/posture/skeleton.h"

namespace morphkit {

/// The Kinect for Windows SDK's joint smoothing (NUI_TRANSFORM_SMOOTH_PARAMETERS), a Holt
/// double-exponential filter per joint with a jitter dead band and a bound on the deviation from
/// the raw position. The defaults are the SDK's documented default preset.
struct HoltFilterOptions {
  double smoothing = 0.5;       ///< fSmoothing in [0, 1): 0 follows the raw data
  double correction = 0.5;      ///< fCorrection in [0, 1]: how fast the trend follows the data
  double prediction = 0.5;      ///< fPrediction >= 0: frames of trend added to the output
  double jitter_radius = 0.05;  ///< fJitterRadius, metres: moves below it are damped
  double max_deviation = 0.04;  ///< fMaxDeviationRadius, metres: output pulled back to raw
};

/// Holt double-exponential smoothing of a Kinect skeleton stream, as the SDK's sample filter
/// (Skeletal Joint Smoothing White Paper) implements it: per joint, a jitter filter (a move of
/// length d <= jitter_radius from the last filtered position is scaled by d / jitter_radius),
/// then filtered = (1 - smoothing) raw + smoothing (filtered + trend), trend = correction
/// (filtered - last filtered) + (1 - correction) trend, output = filtered + prediction trend,
/// pulled back onto the sphere of radius max_deviation around the raw position. An inferred joint
/// (state 1) gets twice both radii; a not-tracked joint (state 0 or a non-finite coordinate)
/// restarts its joint's filter and is written as the previous output (or as given on a first
/// frame).
class HoltFilter {
public:
  /// @throws InvalidInput if an option is out of range.
  explicit HoltFilter(const HoltFilterOptions& options = {});

  /// The filtered next frame (camera space, metres).
  Skeleton filter(const Skeleton& raw, const JointStates& states);

private:
  HoltFilterOptions options_;
  Skeleton filtered_ = Skeleton::Zero(), trend_ = Skeleton::Zero(), raw_ = Skeleton::Zero();
  Skeleton output_ = Skeleton::Zero();
  Eigen::Matrix<int, kJointCount, 1> count_ = Eigen::Matrix<int, kJointCount, 1>::Zero();
  bool started_ = false;
};

}  // namespace morphkit
