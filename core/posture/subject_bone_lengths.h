// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include "core/posture/skeleton.h"

namespace morphkit {

/// A running estimate of a tracked subject's bone lengths from a Kinect stream, shrunk toward a
/// reference body (empirical Bayes). The prior of bone j is s l_ref[j], s the subject's overall
/// size relative to the reference (the median over the bones of m_j / l_ref[j], robust to a few
/// bones placed otherwise; shrunk toward 1 by the factor max(0, 1 - 4 e_s^2 / (s - 1)^2), with
/// e_s^2 = max(mean_j e_j^2 / #bones, size_tolerance^2), so that it moves once it stands two
/// errors away). The observed mean m_j of its
/// tracked lengths has the relative squared error e_j^2 = max(v_j / m_j^2, drift^2) / (n_j / c),
/// v_j their variance over the n_j frames and c the frames over which a Kinect's bone length
/// stays correlated (its drift is slow, so n_j frames hold only about n_j / c independent looks,
/// at least one; and over a stretch shorter than the drift the lengths vary less than they will,
/// hence the floor `drift`, the relative bone-length variation of a Kinect). The subject's
/// proportions differ from the reference's by a relative variance tau^2 = max(0, mean_j ((m_j / (s
/// l_ref[j]) - 1)^2 - e_j^2)) over the bones seen, and
///   l_j = s l_ref[j] + tau^2 / (tau^2 + e_j^2) (m_j - s l_ref[j]).
/// A subject built like the reference keeps its proportions (tau^2 near 0); one built otherwise
/// (another mocap source, other limb ratios) gets its own once they stand out of the drift.
class SubjectBoneLengths {
public:
  /// @param reference  bone lengths of the reference body, metres, > 0 except the root.
  /// @param correlation_frames  c above, >= 1.
  /// @param drift  the floor of the relative standard deviation of a bone's length, >= 0 (0.1:
  ///               below the 0.125 posture-sim --calibrate measures on UTKinect-Action3D).
  /// @throws InvalidInput if a reference bone is not > 0, c < 1, drift or size_tolerance < 0.
  /// @param size_tolerance  sizes within this relative distance of the reference's count as
  ///               the reference's (a Kinect's lengths differ by a few per cent from mocap's).
  explicit SubjectBoneLengths(const BoneLengths& reference, double correlation_frames = 60,
                              double drift = 0.15, double size_tolerance = 0.03);

  /// Adds one frame's bone lengths (metres); `tracked[j]` says whether bone j (joint j and its
  /// parent both tracked) is measured in this frame, `inferred[j]` whether it is only inferred
  /// (either joint reported as inferred). A bone uses its inferred lengths only while it has
  /// fewer than two tracked ones: some trackers never report a joint as tracked (MSR Action3D
  /// gives its feet confidence 0 in nearly every frame), and a guess beats the reference there.
  void add(const BoneLengths& lengths, const Eigen::Matrix<bool, kJointCount, 1>& tracked,
           const Eigen::Matrix<bool, kJointCount, 1>& inferred =
               Eigen::Matrix<bool, kJointCount, 1>::Zero());

  /// The estimate, metres (s l_ref until a bone has been seen twice).
  BoneLengths estimate() const;

  double scale() const;  ///< s before shrinking toward 1 (1 before any bone has been seen)

private:
  BoneLengths reference_;
  double correlation_frames_, drift_, size_tolerance_;
  struct Moments {
    BoneLengths count = BoneLengths::Zero(), sum = BoneLengths::Zero(), sum2 = BoneLengths::Zero();
    void add(int j, double l) { count[j] += 1, sum[j] += l, sum2[j] += l * l; }
  };
  /// The tracked moments of each bone, or its inferred ones while it has fewer than two tracked.
  Moments used() const;
  Moments tracked_, inferred_;
};

}  // namespace morphkit
