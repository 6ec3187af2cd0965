// SPDX-License-Identifier: GPL-3.0-or-later
// Per-frame reconstruction (thesis 5.2.3-5.2.5) on simulated pairs: the correction lowers the
// eq. 5.23 error in camera space on other seeds, robustly to missing and NaN joints.
#include "core/posture/posture_corrector.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <limits>

#include "core/errors.h"
#include "core/posture/joint_features.h"
#include "core/posture/kinect_simulator.h"
#include "core/posture/posture_error.h"
#include "core/posture/procedural_motion.h"
#include "core/posture/random_kinect_errors.h"
#include "core/posture/scale_body.h"
#include "core/posture/train_posture_model.h"

using namespace morphkit;

namespace {

struct Pairs {
  std::vector<Skeleton> kinect, mocap;
  std::vector<JointStates> states;
};

Pairs simulate(std::uint64_t seed, double seconds,
               const std::vector<const char*>& kinds = {"walk", "wave"}, const BodyScale& body = {},
               bool random_errors = false) {
  Pairs p;
  for (const char* kind : kinds) {
    ProceduralMotionOptions m;
    m.kind = kind, m.seed = seed, m.seconds = seconds;
    const std::vector<Skeleton> truth = scale_body(procedural_motion(m), body);
    KinectSimulatorOptions k =
        random_errors ? random_kinect_errors(seed + 100) : KinectSimulatorOptions{};
    k.seed = seed + 100;
    const KinectSimulation sim = simulate_kinect(truth, k);
    p.kinect.insert(p.kinect.end(), sim.skeletons.begin(), sim.skeletons.end());
    p.states.insert(p.states.end(), sim.states.begin(), sim.states.end());
    p.mocap.insert(p.mocap.end(), truth.begin(), truth.end());
  }
  return p;
}

const PostureModel& small_model() {
  static const PostureModel model = [] {
    const Pairs train = simulate(1, 10);
    PostureModelOptions o;
    o.mixture.regions = 10, o.mixture.samples = 30;
    return train_posture_model(train.kinect, train.states, train.mocap, o);
  }();
  return model;
}

std::vector<Skeleton> correct_all(const Pairs& p, const PostureCorrectorOptions& o,
                                  int* appended = nullptr,
                                  const PostureModel& model = small_model()) {
  PostureCorrector corrector(model, o);
  std::vector<Skeleton> out;
  for (std::size_t i = 0; i < p.kinect.size(); ++i)
    out.push_back(corrector.correct(p.kinect[i], p.states[i]).skeleton);
  if (appended) *appended = corrector.appended();
  return out;
}

}  // namespace

TEST_CASE("posture corrector: lowers the camera-space error on unseen seeds", "[posture]") {
  const Pairs test = simulate(2, 5);
  const double raw = posture_error(test.kinect, test.mocap);
  const double corrected = posture_error(correct_all(test, {}), test.mocap);
  PostureCorrectorOptions spatial;
  spatial.weights = {1, 0, 0};
  const double s_only = posture_error(correct_all(test, spatial), test.mocap);
  PostureCorrectorOptions mean;
  mean.spatial = SpatialPredictor::kMeanOffset;
  mean.weights = {1, 0, 0};
  const double baseline = posture_error(correct_all(test, mean), test.mocap);
  WARN("eq. 5.23 error: Kinect " << raw << " m, mean offset " << baseline << " m, S " << s_only
                                 << " m, S+T+R " << corrected << " m");
  CHECK(corrected < 0.6 * raw);
  CHECK(s_only < 0.85 * baseline);
}

TEST_CASE("posture corrector: per-joint precisions beat the fixed weights", "[posture][energy]") {
  const Pairs test = simulate(2, 5);
  PostureCorrectorOptions precise, fixed;
  fixed.precision_weights = false;
  const double with_precisions = posture_error(correct_all(test, precise), test.mocap);
  const double with_fixed = posture_error(correct_all(test, fixed), test.mocap);
  PostureCorrectorOptions spatial;
  spatial.weights = {1, 0, 0};
  const double s_only = posture_error(correct_all(test, spatial), test.mocap);
  WARN("eq. 5.23 error: S " << s_only << " m, S+T+R fixed weights " << with_fixed
                            << " m, S+T+R precisions " << with_precisions << " m");
  CHECK(with_precisions < with_fixed);
  CHECK(with_precisions <= s_only * 1.01);
}

TEST_CASE("posture corrector: incremental learning appends and stays within 10% of offline",
          "[posture]") {
  const Pairs test = simulate(3, 5);
  PostureCorrectorOptions o;
  const double offline = posture_error(correct_all(test, o), test.mocap);
  o.incremental = true;
  int appended = 0;
  const double incremental = posture_error(correct_all(test, o, &appended), test.mocap);
  WARN("offline " << offline << " m, incremental " << incremental << " m, " << appended
                  << " samples appended");
  CHECK(appended > 0);
  // Measured 0.2% worse here (5.21 mm against 5.20 mm; 0.4% better while a confident joint
  // had to have a posterior variance of 1 cm^2 or less, about 4% worse with the first Kinect
  // simulator, whose swapped joints stayed tracked and confident); a guard against regressions.
  CHECK(incremental <= offline * 1.10);
}

TEST_CASE("posture corrector: incremental learning lowers the error on a missing motion",
          "[posture]") {
  // Trained without any wave: the waving hand's spatial prediction is uncertain, so its
  // corrected offset leans on the observation where that is reliable, and appending those
  // frames teaches the model the new motion (scripts/eval-posture.sh, missing wave).
  const Pairs train = simulate(1, 10, {"walk", "turn"});
  const PostureModel model = train_posture_model(train.kinect, train.states, train.mocap, {});
  const Pairs wave = simulate(2, 10, {"wave"});
  PostureCorrectorOptions o;
  const double offline = posture_error(correct_all(wave, o, nullptr, model), wave.mocap);
  o.incremental = true;
  int appended = 0;
  const double incremental = posture_error(correct_all(wave, o, &appended, model), wave.mocap);
  WARN("missing wave: offline " << offline << " m, incremental " << incremental << " m, "
                                << appended << " samples appended");
  CHECK(incremental < 0.95 * offline);
}

TEST_CASE("posture corrector: not-tracked and NaN joints never reach the output", "[posture]") {
  const Pairs test = simulate(4, 1);
  PostureCorrector corrector(small_model());
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (std::size_t i = 0; i < test.kinect.size(); ++i) {
    Skeleton k = test.kinect[i];
    JointStates s = test.states[i];
    // The first frame already misses its right hand and head; later frames lose more.
    k.row(11).setConstant(nan);
    s[3] = 0;
    k.row(3).setConstant(1e6);      // garbage under a not-tracked state is ignored
    if (i % 3 == 0) k(0, 1) = nan;  // the root too
    if (i % 5 == 0) s[4] = 0, s[5] = 0;
    const CorrectedFrame c = corrector.correct(k, s);
    REQUIRE(c.skeleton.allFinite());
    CHECK(c.reliability[11] == 0.0);
    CHECK(c.reliability[3] == 0.0);
    CHECK((c.skeleton.row(3) - test.mocap[i].row(3)).norm() < 0.3);
    CHECK((c.skeleton.row(11) - test.mocap[i].row(11)).norm() < 0.5);
  }
  Skeleton all_nan = Skeleton::Constant(nan);
  CHECK_THROWS_AS(corrector.correct(all_nan, JointStates::Constant(2)), InvalidInput);
}

TEST_CASE("posture corrector: refuses a model of another skeleton and bad options", "[posture]") {
  PostureModel other = small_model();
  other.joints.pop_back();
  CHECK_THROWS_AS(PostureCorrector(other), InvalidInput);
  // A joint whose inputs lack the two tracking-state features (a version 1 model).
  PostureModel positions_only = small_model();
  LocalGpMixtureOptions one;
  one.regions = 1, one.samples = 0;
  const Eigen::MatrixXd X = Eigen::MatrixXd::Random(20, joint_feature_dimension(0) - 2);
  positions_only.joints[0] = LocalGpMixture::train(X, Eigen::MatrixXd::Random(20, 3), one);
  CHECK_THROWS_WITH(PostureCorrector(positions_only),
                    Catch::Contains("HipCenter has 12 features, not 14"));
  PostureCorrectorOptions o;
  o.nearest = 0;
  CHECK_THROWS_AS(PostureCorrector(small_model(), o), InvalidInput);
  o = {};
  o.weights.temporal = -1;
  CHECK_THROWS_AS(PostureCorrector(small_model(), o), InvalidInput);
  o = {};
  o.temporal_memory = 0;
  CHECK_THROWS_AS(PostureCorrector(small_model(), o), InvalidInput);
  o = {};
  o.temporal_damping = 1.5;
  CHECK_THROWS_AS(PostureCorrector(small_model(), o), InvalidInput);
  o = {};
  o.min_reliability = -0.1;
  CHECK_THROWS_AS(PostureCorrector(small_model(), o), InvalidInput);
  o = {};
  o.offset_cutoff = -1;
  CHECK_THROWS_AS(PostureCorrector(small_model(), o), InvalidInput);
}

TEST_CASE("posture corrector: the offset filter smooths the correction, not the posture",
          "[posture]") {
  // Mean |second difference| per joint and frame, metres.
  const auto second_difference = [](const std::vector<Skeleton>& s) {
    double sum = 0;
    for (std::size_t i = 2; i < s.size(); ++i)
      sum += (s[i] - 2 * s[i - 1] + s[i - 2]).rowwise().norm().sum();
    return sum / static_cast<double>(s.size() - 2);
  };
  const Pairs test = simulate(3, 6, {"walk"}, {}, /*random_errors=*/true);
  PostureCorrectorOptions unfiltered;
  unfiltered.offset_cutoff = 0;
  const std::vector<Skeleton> plain = correct_all(test, unfiltered);
  const std::vector<Skeleton> filtered = correct_all(test, {});
  std::vector<Skeleton> plain_offset, filtered_offset;
  for (std::size_t i = 0; i < plain.size(); ++i) {
    plain_offset.push_back(plain[i] - test.kinect[i]);
    filtered_offset.push_back(filtered[i] - test.kinect[i]);
  }
  const double before = second_difference(plain_offset), after = second_difference(filtered_offset);
  INFO("second difference of the correction: " << before << " m unfiltered, " << after
                                               << " m filtered");
  CHECK(after < 0.8 * before);
  // Not at the cost of the error.
  CHECK(posture_error(filtered, test.mocap) < 1.05 * posture_error(plain, test.mocap));
  // A posture held still: the filtered correction converges to the unfiltered one.
  Pairs still;
  for (int i = 0; i < 90; ++i) {
    still.kinect.push_back(test.kinect[0]);
    still.states.push_back(test.states[0]);
  }
  CHECK((correct_all(still, {}).back() - correct_all(still, unfiltered).back())
            .cwiseAbs()
            .maxCoeff() < 1e-3);
}

TEST_CASE(
    "posture corrector: without a spatial term the correction falls back toward the "
    "observation",
    "[posture][generalisation]") {
  // A model that knows nothing (w_S = 0) on subjects of another size: the temporal term alone
  // followed its own extrapolation away from the data where a joint's reliability was 0, and
  // compared the subject's body with the reference's (19 cm against 10 cm raw at 1.95 m).
  for (const BodyScale& body : {BodyScale{0.85, 1, 1}, BodyScale{1.15, 1, 1}}) {
    const Pairs test = simulate(5, 6, {"walk"}, body, /*random_errors=*/true);
    const double raw = posture_error(test.kinect, test.mocap);
    PostureCorrectorOptions o;
    o.weights.spatial = 0;
    const double corrected = posture_error(correct_all(test, o), test.mocap);
    INFO("body " << body.overall << ": raw " << raw << " m, corrected " << corrected << " m");
    CHECK(corrected < raw);
  }
}

TEST_CASE("posture corrector: the damped temporal target beats eq. 5.20's constant velocity",
          "[posture][energy]") {
  // Eq. 5.20's undamped velocity, fed back from the corrected frames, overshoots where a limb
  // turns (measured by scripts/eval-posture.sh, rows "undamped eq. 5.20").
  const std::vector<const char*> motions = {"walk", "wave", "turn"};
  const Pairs train = simulate(1, 10, motions);
  PostureModelOptions small;  // a third of the default model's samples: the same comparison
  small.mixture.regions = 15, small.mixture.samples = 30;
  const PostureModel model = train_posture_model(train.kinect, train.states, train.mocap, small);
  for (const char* motion : motions) {
    const Pairs test = simulate(2, 6, {motion});
    auto error = [&](double damping) {
      PostureCorrectorOptions o;
      o.temporal_damping = damping;
      return posture_error(correct_all(test, o, nullptr, model), test.mocap);
    };
    const double undamped = error(1), damped = error(PostureCorrectorOptions{}.temporal_damping);
    WARN(motion << ", S+T+R: constant velocity (eq. 5.20) " << undamped << " m, damped " << damped
                << " m");
    CHECK(damped < undamped);
  }
}

TEST_CASE("posture corrector: subjects of other sizes and proportions end below raw",
          "[posture][generalisation]") {
  // The model's reference body is the training subject's; these are not.
  const BodyScale bodies[] = {{0.85, 1, 1}, {1.15, 1, 1}, {1, 1.2, 0.9}, {1, 0.85, 1.1}};
  for (const BodyScale& body : bodies) {
    const Pairs test = simulate(4, 10, {"walk", "wave"}, body);
    const double raw = posture_error(test.kinect, test.mocap);
    PostureCorrectorOptions o;
    const double corrected = posture_error(correct_all(test, o), test.mocap);
    o.subject_lengths = false;
    const double reference = posture_error(correct_all(test, o), test.mocap);
    INFO("body " << body.overall << " arms " << body.arms << " legs " << body.legs << ": raw "
                 << raw << " m, corrected " << corrected << " m, reference output " << reference
                 << " m");
    CHECK(corrected < raw);
    CHECK(corrected < reference);
  }
}

TEST_CASE("posture corrector: the subject's own bone lengths change nothing for the training body",
          "[posture][generalisation]") {
  const Pairs test = simulate(2, 10);
  PostureCorrectorOptions o;
  const double corrected = posture_error(correct_all(test, o), test.mocap);
  o.subject_lengths = false;
  const double reference = posture_error(correct_all(test, o), test.mocap);
  CHECK(corrected <= 1.02 * reference);
}

TEST_CASE(
    "posture corrector: motions missing from training, under unseen error models, end "
    "below raw",
    "[posture][generalisation]") {
  // small_model() knows walk and wave with the default error model only.
  for (const char* kind : {"reach", "hide", "cross", "calibrate"}) {
    const Pairs test = simulate(7, 8, {kind}, {}, /*random_errors=*/true);
    const double raw = posture_error(test.kinect, test.mocap);
    const double corrected = posture_error(correct_all(test, {}), test.mocap);
    INFO(kind << ": raw " << raw << " m, corrected " << corrected << " m");
    CHECK(corrected < raw);
  }
}

TEST_CASE("posture corrector: the whole recording's body keeps every bone one length",
          "[posture][generalisation]") {
  // A subject with longer arms and shorter legs than the training body: the running estimate
  // moves as frames come in, the whole recording's does not.
  const Pairs test = simulate(6, 6, {"wave"}, BodyScale{1, 1.15, 0.9}, /*random_errors=*/true);
  const auto spread = [](const std::vector<Skeleton>& s) {  // largest relative range of a bone
    BoneLengths lo = BoneLengths::Constant(1e9), hi = BoneLengths::Zero();
    for (const Skeleton& f : s)
      lo = lo.cwiseMin(bone_lengths(f)), hi = hi.cwiseMax(bone_lengths(f));
    return ((hi - lo).tail(kJointCount - 1).array() / hi.tail(kJointCount - 1).array()).maxCoeff();
  };
  const std::vector<Skeleton> running = correct_all(test, {});
  PostureCorrector corrector(small_model());
  corrector.estimate_subject(test.kinect, test.states);
  std::vector<Skeleton> whole;
  for (std::size_t i = 0; i < test.kinect.size(); ++i)
    whole.push_back(corrector.correct(test.kinect[i], test.states[i]).skeleton);
  const double raw = posture_error(test.kinect, test.mocap);
  INFO("bone spread: running " << spread(running) << ", whole " << spread(whole) << "; error raw "
                               << raw << " m, running " << posture_error(running, test.mocap)
                               << " m, whole " << posture_error(whole, test.mocap) << " m");
  CHECK(spread(whole) < 0.1 * spread(running));
  CHECK(posture_error(whole, test.mocap) < raw);
  CHECK(posture_error(whole, test.mocap) < posture_error(running, test.mocap));
  PostureCorrector late(small_model());
  late.correct(test.kinect[0], test.states[0]);
  CHECK_THROWS_AS(late.estimate_subject(test.kinect, test.states), InvalidInput);
  CHECK_THROWS_AS(PostureCorrector(small_model()).estimate_subject(test.kinect, {}), InvalidInput);
}

TEST_CASE("posture corrector: the novelty fallback shrinks the correction toward the observation",
          "[posture][generalisation]") {
  const Pairs test = simulate(8, 4, {"reach"}, {}, /*random_errors=*/true);
  const auto displacement = [&](const std::vector<Skeleton>& s) {
    double sum = 0;
    for (std::size_t i = 0; i < s.size(); ++i)
      sum += (s[i] - test.kinect[i]).rowwise().norm().mean();
    return sum / static_cast<double>(s.size());
  };
  PostureCorrectorOptions o;
  o.rigid_bones = false;
  o.fallback_novelty = 0;  // off
  const std::vector<Skeleton> whole = correct_all(test, o);
  o.fallback_novelty = 1e12;  // never reached: the correction as it is
  CHECK(correct_all(test, o) == whole);
  o.fallback_novelty = 4;
  const double partial = displacement(correct_all(test, o));
  o.fallback_novelty = 1e-12;  // everything novel: the observation
  const double none = displacement(correct_all(test, o));
  INFO("displacement from raw: " << displacement(whole) << " m whole, " << partial
                                 << " m at novelty 4, " << none << " m at 1e-12");
  CHECK(partial < displacement(whole));
  CHECK(none < 1e-6);
  o.fallback_novelty = -1;
  CHECK_THROWS_AS(PostureCorrector(small_model(), o), InvalidInput);
}
