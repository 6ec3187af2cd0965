// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include "core/posture/skeleton.h"

namespace morphkit {

/// Retargeting (thesis 5.1): the same posture with the given bone lengths. HipCenter stays where
/// it is and every bone keeps its direction; joints are placed from the root outwards. The inverse
/// is retarget(retarget(s, lengths), bone_lengths(s)), exact up to rounding.
/// @param lengths  metres, entry j the bone from kJointParent[j] to j (entry 0 ignored), > 0.
/// @throws InvalidInput naming the bone ("cannot retarget bone ShoulderCenter-Head: ...") if a
///   joint of `s` is not finite, a bone of `s` has length below 1e-9 m (its direction is
///   undefined: two joints at one point, as in an untracked Kinect frame) or a target length is
///   not positive and finite.
Skeleton retarget(const Skeleton& s, const BoneLengths& lengths);

}  // namespace morphkit
