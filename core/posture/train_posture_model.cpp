// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/posture/train_posture_model.h"

#include <chrono>
#include <string>

#include "core/errors.h"
#include "core/posture/joint_features.h"
#include "core/posture/normalisation.h"
#include "core/posture/retarget.h"

namespace morphkit {

PostureModel train_posture_model(const std::vector<Skeleton>& kinect,
                                 const std::vector<JointStates>& states,
                                 const std::vector<Skeleton>& mocap,
                                 const PostureModelOptions& options,
                                 std::vector<JointTrainingStats>* stats,
                                 const std::function<void(double)>& progress) {
  const std::size_t n = kinect.size();
  if (states.size() != n) {
    throw InvalidInput(std::to_string(n) + " Kinect frames but " + std::to_string(states.size()) +
                       " rows of tracking states");
  }
  if (mocap.size() != n) {
    throw InvalidInput(std::to_string(n) + " Kinect frames but " + std::to_string(mocap.size()) +
                       " mocap frames");
  }
  if (n == 0) throw InvalidInput("no training frames");
  PostureModel model;
  model.options = options;
  LocalGpMixtureOptions mixture = options.mixture;
  if (options.full) mixture.regions = 1, mixture.samples = 0;
  model.options.mixture = mixture;

  BoneLengths mean_lengths = BoneLengths::Zero();
  for (const Skeleton& m : mocap) mean_lengths += bone_lengths(m) / static_cast<double>(n);
  model.reference = retarget(Normalisation::of(mocap[0]).apply(mocap[0]), mean_lengths);

  std::vector<Skeleton> k(n), m(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Normalisation t = Normalisation::of(kinect[i]);
    k[i] = retarget(t.apply(kinect[i]), mean_lengths);
    m[i] = retarget(t.apply(mocap[i]), mean_lengths);
  }
  if (stats) stats->assign(kJointCount, {});
  for (int j = 0; j < kJointCount; ++j) {
    const auto start = std::chrono::steady_clock::now();
    Eigen::MatrixXd X(n, joint_feature_dimension(j)), Y(n, 3);
    for (std::size_t i = 0; i < n; ++i) {
      X.row(i) = joint_features(k[i], states[i], j);
      Y.row(i) = m[i].row(j) - k[i].row(j);
    }
    LocalGpMixtureStats s;
    const auto joint_progress = [&](double f) {
      if (progress) progress((j + f) / kJointCount);
    };
    model.joints.push_back(LocalGpMixture::train(X, Y, mixture, &s, joint_progress));
    if (stats) {
      (*stats)[j].mixture = s;
      (*stats)[j].seconds =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    }
  }
  return model;
}

}  // namespace morphkit
