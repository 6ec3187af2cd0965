// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include "core/posture/skeleton.h"

namespace morphkit {

/// The skeleton near `s` whose bones have the given lengths: Gauss-Seidel projection of the bone
/// constraints |p_j - p_parent(j)| = lengths[j] (position-based dynamics), each bone's error split
/// equally between its two joints, `iterations` sweeps over the bones in index order. Unlike
/// retarget(), which rebuilds the skeleton from the root along its bone directions and carries
/// each joint's error down to its children, this moves every joint only as far as the lengths
/// need. After 20 sweeps the lengths are within about 1e-3 relative of the targets on postures
/// whose bones are within 20 % of them (tests/core/posture/fit_bone_lengths_test.cpp).
/// @param lengths  metres, > 0 except the root's.
/// @throws InvalidInput if a length is not > 0 or iterations < 1.
Skeleton fit_bone_lengths(const Skeleton& s, const BoneLengths& lengths, int iterations = 20);

/// `lengths` with each left/right pair of bones (ShoulderLeft/Right ... FootLeft/Right) set to the
/// mean of the two: a human body is symmetric, a Kinect's estimate of it is not.
BoneLengths symmetric_bone_lengths(const BoneLengths& lengths);

}  // namespace morphkit
