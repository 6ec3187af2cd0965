// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <vector>

#include "core/posture/skeleton.h"

namespace morphkit {

/// Another body for the same motion: every bone times `overall`, arm bones (shoulder to hand,
/// both sides) also times `arms`, leg bones (hip to foot) also times `legs`.
struct BodyScale {
  double overall = 1;
  double arms = 1;
  double legs = 1;
};

/// The motion `frames` (camera space, metres) performed by a body scaled by `scale`: each frame
/// keeps its bone directions and HipCenter's x and z; the whole sequence is shifted in y so that
/// the lower foot of the first frame stays at its height (the subject keeps standing on the
/// floor). Identity for the default scale.
/// @throws InvalidInput if a factor is not in (0, 10] or a frame has a zero-length bone.
std::vector<Skeleton> scale_body(const std::vector<Skeleton>& frames, const BodyScale& scale);

}  // namespace morphkit
