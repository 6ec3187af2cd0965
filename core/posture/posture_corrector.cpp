// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/posture/posture_corrector.h"

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

#include "core/errors.h"
#include "core/posture/fit_bone_lengths.h"
#include "core/posture/joint_features.h"
#include "core/posture/median.h"
#include "core/posture/normalisation.h"
#include "core/posture/retarget.h"

namespace morphkit {
namespace {

OneEuroFilterOptions offset_filter_options(const PostureCorrectorOptions& options) {
  if (!std::isfinite(options.offset_cutoff) || options.offset_cutoff < 0) {
    throw InvalidInput("posture corrector: offset cutoff must be >= 0");
  }
  OneEuroFilterOptions o = options.output_filter;
  if (options.offset_cutoff > 0) o.min_cutoff = options.offset_cutoff;
  o.beta = options.offset_beta;  // OneEuroFilter checks beta >= 0 and finite
  return o;
}

}  // namespace

PostureCorrector::PostureCorrector(PostureModel model, const PostureCorrectorOptions& options)
    : model_(std::move(model)),
      options_(options),
      subject_(bone_lengths(model_.reference)),
      output_filter_(options.output_filter),
      offset_filter_(offset_filter_options(options)) {
  if (model_.joints.size() != static_cast<std::size_t>(kJointCount)) {
    throw InvalidInput("posture model has " + std::to_string(model_.joints.size()) +
                       " joints, not 20");
  }
  if (options_.nearest < 1 || options_.neighbours < 1 || options_.calibration_frames < 1) {
    throw InvalidInput(
        "posture corrector: nearest, neighbours and calibration frames must be >= 1");
  }
  // Also validates the weights before the first frame.
  minimise_posture_energy(JointEnergy{}, options_.weights);
  for (LocalGpMixture& mixture : model_.joints) {
    mixture.set_nearest(options_.nearest);
    mixture.set_weights(options_.mixture_weights);
  }
  if (!(options_.temporal_memory > 0 && options_.temporal_memory <= 1)) {
    throw InvalidInput("posture corrector: temporal memory must be in (0, 1]");
  }
  if (!std::isfinite(options_.novelty_scale) || options_.novelty_scale < 0 ||
      !std::isfinite(options_.fallback_novelty) || options_.fallback_novelty < 0) {
    throw InvalidInput("posture corrector: novelty scale and fallback novelty must be >= 0");
  }
  if (!(options_.min_reliability >= 0 && options_.min_reliability <= 1)) {
    throw InvalidInput("posture corrector: min reliability must be in [0, 1]");
  }
  if (!(options_.temporal_damping >= 0 && options_.temporal_damping <= 1)) {
    throw InvalidInput("posture corrector: temporal damping must be in [0, 1]");
  }
  // The error of a Kinect joint taken as it is, as the training set shows it, per tracking
  // state: the stored inputs carry the joint's inferred flag (joint_features()), and inferred
  // joints (occluded, or swapped when facing away) err many times more than tracked ones. For
  // y ~ N(0, s I_3), |y|^2 / s is chi-square with 3 degrees of freedom, median 2.366, so
  // s_O = median |y|^2 / 2.366 (at least 1 mm^2; the median, robust to the few large offsets of
  // a state). A joint never inferred in training takes the largest inferred s_O of the model.
  double largest_inferred = 0;
  for (int j = 0; j < kJointCount; ++j) {
    std::vector<double> squared[2];  // tracked, inferred
    for (const auto& r : model_.joints[j].regions()) {
      const Eigen::MatrixXd& x = r.gp.inputs();
      if (x.cols() != joint_feature_dimension(j)) {
        throw InvalidInput("posture model: joint " + std::string(kJointNames[j]) + " has " +
                           std::to_string(x.cols()) + " features, not " +
                           std::to_string(joint_feature_dimension(j)));
      }
      const Eigen::MatrixXd& y = r.gp.targets();
      for (Eigen::Index i = 0; i < y.rows(); ++i) {
        squared[joint_features_inferred(x.row(i))].push_back(y.row(i).head<3>().squaredNorm());
      }
    }
    observation_variance_[0][j] = std::max(median(squared[0]) / 2.366, 1e-6);
    // 0 marks a joint never inferred in training, filled in below.
    observation_variance_[1][j] =
        squared[1].empty() ? 0.0 : std::max(median(squared[1]) / 2.366, 1e-6);
    largest_inferred = std::max(largest_inferred, observation_variance_[1][j]);
  }
  for (int j = 0; j < kJointCount; ++j) {
    double& inferred = observation_variance_[1][j];
    if (inferred == 0) inferred = std::max(largest_inferred, observation_variance_[0][j]);
  }
  temporal_variance_ = observation_variance_[0];
  if (options_.spatial != SpatialPredictor::kGp) {
    const int k = options_.spatial == SpatialPredictor::kMeanOffset ? INT_MAX : options_.neighbours;
    for (const LocalGpMixture& mixture : model_.joints) {
      Eigen::Index n = 0;
      for (const auto& r : mixture.regions()) n += r.gp.inputs().rows();
      const auto& first = mixture.regions()[0].gp;
      Eigen::MatrixXd X(n, first.inputs().cols()), Y(n, first.targets().cols());
      Eigen::Index i = 0;
      for (const auto& r : mixture.regions()) {
        X.middleRows(i, r.gp.inputs().rows()) = r.gp.inputs();
        Y.middleRows(i, r.gp.inputs().rows()) = r.gp.targets();
        i += r.gp.inputs().rows();
      }
      baselines_.emplace_back(std::move(X), std::move(Y), k);
    }
  }
}

Skeleton PostureCorrector::fill_missing(const Skeleton& kinect, JointStates* states) const {
  bool missing[kJointCount];
  int left = 0;
  for (int j = 0; j < kJointCount; ++j) {
    missing[j] = (*states)[j] == 0 || !kinect.row(j).allFinite();
    if (missing[j]) (*states)[j] = 0, ++left;
  }
  if (left == kJointCount) throw InvalidInput("no joint of the frame is tracked");
  // A missing joint keeps the bone of the previous frame (or of the reference skeleton) to a
  // known neighbour; repeated until every joint is placed, since the neighbour may be filled too.
  const Skeleton& bones = raw_.empty() ? model_.reference : raw_.back();
  const auto bone = [&](int j) -> Eigen::RowVector3d {
    return bones.row(j) - bones.row(kJointParent[j]);
  };
  Skeleton s = kinect;
  while (left > 0) {
    for (int j = 0; j < kJointCount; ++j) {
      if (!missing[j]) continue;
      const int p = kJointParent[j];
      if (p >= 0 && !missing[p]) {
        s.row(j) = s.row(p) + bone(j);
      } else {
        int child = -1;
        for (int c = 0; c < kJointCount && child < 0; ++c)
          if (kJointParent[c] == j && !missing[c]) child = c;
        if (child < 0) continue;
        s.row(j) = s.row(child) - bone(child);
      }
      missing[j] = false;
      --left;
    }
  }
  return s;
}

void PostureCorrector::add_subject_lengths(const Skeleton& kinect, const JointStates& states) {
  Eigen::Matrix<bool, kJointCount, 1> tracked, inferred;
  tracked[0] = inferred[0] = false;
  for (int j = 1; j < kJointCount; ++j) {
    const int a = states[j], b = states[kJointParent[j]];
    tracked[j] = a == 2 && b == 2;
    inferred[j] = !tracked[j] && a >= 1 && b >= 1;
  }
  subject_.add(bone_lengths(kinect), tracked, inferred);  // skips non-finite lengths
}

void PostureCorrector::estimate_subject(const std::vector<Skeleton>& frames,
                                        const std::vector<JointStates>& states) {
  if (frames.size() != states.size()) {
    throw InvalidInput("posture corrector: the recording's frames and states differ in count");
  }
  if (frames_ > 0) throw InvalidInput("posture corrector: the subject is estimated before frame 1");
  if (!options_.subject_lengths) return;
  for (std::size_t f = 0; f < frames.size(); ++f) add_subject_lengths(frames[f], states[f]);
  subject_fixed_ = true;
}

CorrectedFrame PostureCorrector::correct(const Skeleton& kinect, const JointStates& states) {
  JointStates st = states;
  const Skeleton k = fill_missing(kinect, &st);
  if (frames_ < options_.calibration_frames) {
    const BoneLengths l = bone_lengths(k);
    for (int j = 1; j < kJointCount; ++j) {
      if (st[j] == 2 && st[kJointParent[j]] == 2)
        calibration_sum_[j] += l[j], ++calibration_count_[j];
    }
  }
  if (options_.subject_lengths && !subject_fixed_) add_subject_lengths(k, st);
  const BoneLengths reference = bone_lengths(model_.reference);
  BoneLengths l0 = reference;
  if (!options_.reference_lengths) {
    for (int j = 1; j < kJointCount; ++j)
      if (calibration_count_[j] > 0) l0[j] = calibration_sum_[j] / calibration_count_[j];
  }
  const std::size_t h = raw_.size();
  CorrectedFrame out;
  out.reliability = joint_reliability(k, st, h >= 1 ? &raw_[h - 1] : nullptr,
                                      h >= 2 ? &raw_[h - 2] : nullptr, l0, options_.reliability);

  const Normalisation t = Normalisation::of(k);
  const Skeleton X = retarget(t.apply(k), reference);
  const bool temporal = corrected_.size() >= 2;
  Skeleton yt = Skeleton::Zero();
  if (temporal) {
    const double lambda = options_.temporal_damping;
    yt = (1 + lambda) * t.apply(corrected_[1]) - lambda * t.apply(corrected_[0]) - X;
  }
  Skeleton M = X;
  const bool gp = options_.spatial == SpatialPredictor::kGp;
  Reliability novelty = Reliability::Zero();
  // Both uses of the novelty act only above their thresholds: below the lower one its exact value
  // is not needed (LocalGpMixture::novelty() stops early there).
  const double novelty_enough = options_.novelty_scale > 0 && options_.fallback_novelty > 0
                                    ? std::min(options_.novelty_scale, options_.fallback_novelty)
                                    : std::max(options_.novelty_scale, options_.fallback_novelty);
  for (int j = 0; j < kJointCount; ++j) {
    const Eigen::RowVectorXd x = joint_features(X, st, j);
    Eigen::RowVectorXd mu;
    double variance = 0, noise = 0;
    if (gp) {
      model_.joints[j].predict(x, &mu, &variance, &noise);
      if (novelty_enough > 0) novelty[j] = model_.joints[j].novelty(x, novelty_enough);
    } else {
      mu = baselines_[j].predict(x);
    }
    JointEnergy e;
    e.spatial_mean = mu.head<3>();
    e.has_temporal = temporal;
    e.temporal_offset = yt.row(j);
    e.reliability = std::max(out.reliability[j], options_.min_reliability);
    if (gp && options_.precision_weights) {
      e.spatial_variance = std::max(variance + noise, 1e-10);
      if (options_.novelty_scale > 0) {
        e.spatial_variance *= std::max(1.0, novelty[j] / options_.novelty_scale);
      }
      e.temporal_variance = std::max(temporal_variance_[j], 1e-10);
      e.observation_variance = observation_variance_[st[j] == 1][j];
      if (temporal) {
        // The disagreement of the two predictions estimates s_T + s_S; the GP's own s_S is
        // far too small on held-out motion (docs/man/posture-correct.md), so it is not
        // subtracted: the temporal variance is an upper bound.
        const double d = (e.temporal_offset - e.spatial_mean).squaredNorm() / 3;
        const double a = temporal_seen_ ? options_.temporal_memory : 1.0;
        temporal_variance_[j] = (1 - a) * temporal_variance_[j] + a * d;
      }
    }
    const Eigen::RowVector3d y = minimise_posture_energy(e, options_.weights);
    M.row(j) += y;
    // Confidence of the corrected offset: with precision weights, its posterior variance under
    // all three terms, 1 / (w_S / s_S + w_T / s_T + w_R r^2 / s_O) with w_S + w_T + w_R taken
    // as 1; with fixed weights, the spatial variance alone.
    double confidence_variance = variance;
    if (gp && options_.precision_weights) {
      const PostureEnergyWeights& w = options_.weights;
      const double sum = w.spatial + (temporal ? w.temporal : 0.0) + w.reliability;
      const double precision =
          (w.spatial / e.spatial_variance + (temporal ? w.temporal / e.temporal_variance : 0.0) +
           w.reliability * e.reliability * e.reliability / e.observation_variance) /
          std::max(sum, 1e-12);
      confidence_variance = 1 / std::max(precision, 1e-300);
    }
    if (options_.incremental && gp && out.reliability[j] >= options_.incremental_reliability &&
        confidence_variance <= options_.incremental_variance &&
        model_.joints[j].append(x, y, options_.new_region_similarity,
                                options_.max_region_samples) >= 0) {
      ++out.appended;
    }
  }
  if (temporal) temporal_seen_ = true;
  // The temporal target compares postures in the reference body (X is retargeted to it): the
  // posture before it moves to the subject's body, in camera space.
  const Skeleton model_body = t.invert(M);
  if (out.appended > 0) model_.options.incremental = true;
  appended_ += out.appended;
  // The subject's bones, estimated once per frame (SubjectBoneLengths::estimate() is O(bones)
  // but not free), the reference's without subject_lengths.
  const BoneLengths subject = options_.subject_lengths ? subject_.estimate() : reference;
  if (options_.subject_lengths && subject != reference) {
    // The posture M in the reference body, moved to the subject's: each joint by how much its
    // place along the bone chain changes with the lengths, so that M is kept as it is when the
    // subject is built like the reference (a retarget alone would re-chain M's bone directions
    // and carry the error of one joint down to its children).
    M += retarget(M, subject) - retarget(M, reference);
  }
  if (gp && (options_.offset_cutoff > 0 || options_.fallback_novelty > 0)) {
    Skeleton offset = t.invert(M) - k;
    if (options_.fallback_novelty > 0) {
      for (int j = 0; j < kJointCount; ++j) {
        if (novelty[j] > options_.fallback_novelty)
          offset.row(j) *= options_.fallback_novelty / novelty[j];
      }
    }
    if (options_.offset_cutoff > 0)
      offset = offset_filter_.filter(offset, JointStates::Constant(2));
    M = t.apply(k + offset);
  }
  if (options_.smooth_output)
    M = t.apply(output_filter_.filter(t.invert(M), JointStates::Constant(2)));
  if (options_.rigid_bones) M = fit_bone_lengths(M, symmetric_bone_lengths(subject));
  out.skeleton = t.invert(M);

  raw_.push_back(k);
  corrected_.push_back(model_body);
  if (raw_.size() > 2) raw_.pop_front();
  if (corrected_.size() > 2) corrected_.pop_front();
  ++frames_;
  return out;
}

}  // namespace morphkit
