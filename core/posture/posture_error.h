// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <vector>

#include "core/posture/skeleton.h"

namespace morphkit {

/// Reconstruction error of thesis eq. 5.23: the Euclidean distance between corresponding joints
/// of two posture sequences, averaged over the I = 20 joints and T frames. Metres.
/// @throws InvalidInput if the sequences differ in length or are empty.
double posture_error(const std::vector<Skeleton>& a, const std::vector<Skeleton>& b);

}  // namespace morphkit
