// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include "core/triangulation/check_compatible_mesh.h"
#include "core/triangulation/keyframe_mesh.h"

namespace morphkit {

/// The validity check of a keyframe mesh: at least 2 shapes, then check_compatible_mesh() of the
/// pair (shape 0, shape k) for k = 1..K-1, which together check every invariant in every shape
/// (topology, loops and input order once per pair; signed areas, finiteness and simple boundaries
/// in each shape). With K = 2 the result is exactly check_compatible_mesh() of the pair; with K > 2
/// a problem is prefixed "shapes 0 and k: " (in it, "source" is shape 0 and "target" shape k).
/// Never throws on a malformed mesh.
MeshValidity check_keyframe_mesh(const KeyframeMesh& mesh);

}  // namespace morphkit
