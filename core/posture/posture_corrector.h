// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <deque>
#include <vector>

#include "core/posture/joint_reliability.h"
#include "core/posture/nearest_neighbour_offsets.h"
#include "core/posture/one_euro_filter.h"
#include "core/posture/posture_energy.h"
#include "core/posture/posture_model.h"
#include "core/posture/subject_bone_lengths.h"

namespace morphkit {

/// Where the spatial prediction mu of each joint comes from.
enum class SpatialPredictor {
  kGp,                ///< the model's local GP mixtures (eq. 5.13)
  kMeanOffset,        ///< baseline (a): the mean offset of the model's stored training samples
  kNearestNeighbours  ///< baseline (b): the mean offset of the k nearest stored samples
};

struct PostureCorrectorOptions {
  PostureEnergyWeights weights;  ///< w_S, w_T, w_R (0.6 / 0.2 / 0.2)
  int nearest = 9;               ///< L, local models per prediction (thesis 5.2.2: 9)
  MixtureWeights mixture_weights = MixtureWeights::kRelativeDistance;
  SpatialPredictor spatial = SpatialPredictor::kGp;
  int neighbours = 5;              ///< k of kNearestNeighbours
  int calibration_frames = 30;     ///< bone lengths l0: mean over the first frames' tracked bones
  bool reference_lengths = false;  ///< use the model's reference bone lengths as l0 instead
  JointReliabilityOptions reliability;
  bool incremental = false;              ///< Algorithm 5.2 after every frame (kGp only)
  double incremental_reliability = 0.9;  ///< a joint is confident at this reliability or more
  /// ... and at most this posterior variance of its corrected offset, m^2 (10 cm per
  /// coordinate). With the reliability term, a joint of reliability >= 0.9 is always below it
  /// unless its tracking state's s_O is large; 1e-4 (1 cm) kept out exactly the joints a
  /// missing motion needs learnt (docs/man/posture-correct.md).
  double incremental_variance = 0.01;
  double new_region_similarity = 1e-3;  ///< w_similar: below it a new local model starts
  int max_region_samples = 100;         ///< a local model takes no more samples past this
  /// Weigh the terms of eq. 5.22 per joint by their precisions (posture_energy.h): the spatial
  /// term by 1 / (GP predictive variance + noise), the temporal term by 1 / a running mean of
  /// |y_T - mu|^2, the reliability term by r^2 / s_O, s_O the error variance of a Kinect joint
  /// taken as it is, per tracking state (tracked or inferred): median |y|^2 / 2.366 over the
  /// joint's stored training offsets of that state (the median of chi-square with 3 degrees of
  /// freedom). The weights w_S, w_T, w_R multiply these.
  /// false: fixed weights, the terms as plain squared distances. Only with kGp (the baselines
  /// have no variance); the baselines always use fixed weights.
  bool precision_weights = true;
  double temporal_memory = 0.1;  ///< the running mean's update rate per frame, (0, 1]
  /// lambda of the temporal target y_T = (1 + lambda) M_{t-1} - lambda M_{t-2} - X_t, [0, 1]:
  /// the constant velocity of eq. 5.20 at 1, damped below (0 keeps the previous posture). The
  /// undamped velocity, fed back from the corrected frames, overshoots where a limb turns; 0.25
  /// was chosen on the tuning seeds of scripts/eval-posture.sh (docs/man/posture-correct.md).
  double temporal_damping = 0.25;
  /// The corrected skeleton takes the subject's own bone lengths (SubjectBoneLengths: the
  /// tracked lengths so far, shrunk toward the model's reference body scaled to the subject's
  /// size), not the reference (the training subjects'). Model space stays the reference body
  /// (the GP inputs are retargeted to it); only the output is retargeted to the subject. false:
  /// the output keeps the reference lengths (the thesis' model space).
  bool subject_lengths = true;
  /// Know when the model does not know: with precision weights, the spatial variance is
  /// multiplied by max(1, novelty / novelty_scale), novelty the squared distance of the joint's
  /// features to the nearest training sample in units of the typical spacing of the training
  /// samples (LocalGpMixture::novelty()). Far from the training data the spatial term fades and
  /// the correction falls back smoothly to the temporal and reliability terms, that is toward
  /// the observation. 0: off (the GP's own variance alone).
  double novelty_scale = 0;
  /// Fall back toward the observation far from the training data: each joint's correction
  /// offset (camera space, after the move to the subject's body, before the offset filter and the
  /// rigid fit) is multiplied by min(1, fallback_novelty / novelty), novelty as for novelty_scale.
  /// The correction stays whole within that novelty and shrinks in proportion beyond it, never
  /// away from the observation. Only with kGp. 0: off. 256: the smallest power of 2 within 1%
  /// of off on scripts/eval-posture-generalise.sh tune (docs/man/posture-correct.md item 7).
  double fallback_novelty = 256;
  /// The corrected skeleton gets rigid, symmetric bones: fitted (fit_bone_lengths(), joints
  /// moved as little as the lengths need) to the subject's estimated lengths (the reference's
  /// without subject_lengths), each left/right pair at its mean. A real body does not stretch;
  /// the offsets of eq. 5.22 are found joint by joint and do not keep bone lengths.
  bool rigid_bones = true;
  /// The reliability term weighs each joint's observation by at least this reliability, in
  /// [0, 1]: a joint of reliability 0 (not tracked, or its bones far off) would otherwise have
  /// only the temporal term where the spatial prediction is vague, and follow its own
  /// extrapolation away from the data (0.3: chosen on scripts/eval-posture-generalise.sh tune;
  /// 0 keeps the reliability of joint_reliability() as it is).
  double min_reliability = 0.3;
  /// The corrected postures through a one-euro filter (OneEuroFilter with these options) before
  /// the rigid fit (so that the bones stay rigid): a Kinect's jitter passes through the
  /// correction. It lags (docs/man/posture-correct.md, item 8). The temporal term still uses the
  /// unfiltered corrections. false: no filter.
  bool smooth_output = false;
  OneEuroFilterOptions output_filter;  ///< also gives the stream's rate to the offset filter
  /// Filter the correction, not the posture: the offset of the corrected skeleton from the
  /// (filled) Kinect frame, in camera space before the rigid fit, goes through a one-euro filter
  /// (OneEuroFilter: cutoff offset_cutoff Hz at rest plus offset_beta Hz per m/s of the offset's
  /// own speed; rate and derivative cutoff of output_filter) and is added back to the frame. The
  /// local models taking turns frame by frame make the offset jitter by millimetres; where the
  /// offset itself moves fast (a swap undone, an occlusion) the cutoff rises and it follows. The
  /// posture itself is not filtered, so a moving joint does not lag. Chosen on
  /// scripts/eval-posture-generalise.sh tune (docs/man/posture-correct.md). Only with kGp (the
  /// baselines stay as they were). 0 cutoff: off.
  double offset_cutoff = 1;
  double offset_beta = 30;
};

/// One corrected frame.
struct CorrectedFrame {
  Skeleton skeleton;        ///< camera space, metres, always finite
  Reliability reliability;  ///< per joint, [0, 1]
  int appended = 0;         ///< samples added by incremental learning on this frame
};

/// Per-frame posture reconstruction (thesis 5.2.3-5.2.5): a Kinect frame goes into model space
/// (normalised, retargeted to the reference bone lengths); each joint's offset minimises
/// w_S E_S + w_T E_T + w_R E_R exactly (minimise_posture_energy()); the result is mapped back to
/// camera space. Keeps the last two corrected frames (E_T), the bone-length calibration
/// (reliability) and, with `incremental`, updates the model. Not-tracked joints (state 0) and
/// joints with a non-finite coordinate are filled before normalisation: from the parent along
/// the previous frame's bone, or along the reference bone on a first frame, and get
/// reliability 0.
class PostureCorrector {
public:
  /// @throws InvalidInput if the model has not 20 joints or an option is out of range.
  PostureCorrector(PostureModel model, const PostureCorrectorOptions& options = {});

  /// Corrects the next frame of a stream. @throws InvalidInput if no joint is usable or the
  /// frame cannot be normalised (hip and shoulder axes vertical).
  CorrectedFrame correct(const Skeleton& kinect, const JointStates& states);

  /// Offline use (posture-correct on a file): the subject's bone estimate (item 6 of
  /// docs/man/posture-correct.md) takes every frame of the recording before the first one is
  /// corrected, so that every frame gets the body of the whole recording, and the output's bones
  /// keep one length from the first frame to the last. Call before correct(); the frames' lengths
  /// are not added again while correcting. Nothing changes without subject_lengths.
  /// @param frames, states  the recording, camera space, metres (non-finite joints skipped).
  /// @throws InvalidInput if they differ in count or a frame has been corrected already.
  void estimate_subject(const std::vector<Skeleton>& frames,
                        const std::vector<JointStates>& states);

  const PostureModel& model() const { return model_; }
  int appended() const { return appended_; }  ///< samples added so far

private:
  Skeleton fill_missing(const Skeleton& kinect, JointStates* states) const;
  void add_subject_lengths(const Skeleton& kinect, const JointStates& states);

  PostureModel model_;
  PostureCorrectorOptions options_;
  std::vector<NearestNeighbourOffsets> baselines_;
  BoneLengths calibration_sum_ = BoneLengths::Zero();
  BoneLengths calibration_count_ = BoneLengths::Zero();
  SubjectBoneLengths subject_;
  bool subject_fixed_ = false;  // estimate_subject() has seen the whole recording
  OneEuroFilter output_filter_;
  OneEuroFilter offset_filter_;
  std::deque<Skeleton> raw_;        // last two filled Kinect frames, camera space
  std::deque<Skeleton> corrected_;  // last two corrected frames in the reference body, camera space
  // Per tracking state (0 tracked or not tracked, 1 inferred) and joint: the median squared
  // training offset / 2.366, m^2.
  Reliability observation_variance_[2];
  Reliability temporal_variance_;  // per joint: running mean of |y_T - mu|^2 / 3, m^2
  bool temporal_seen_ = false;
  int frames_ = 0;
  int appended_ = 0;
};

}  // namespace morphkit
