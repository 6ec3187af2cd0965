// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Header-only fixture of the keyframe mesh tests.
#include "core/triangulation/check_helpers.h"
#include "core/triangulation/keyframe_mesh.h"

namespace morphkit::test {

/// One triangle in three shapes (scaled by 1, 2 and 3): a valid keyframe mesh of K = 3.
inline KeyframeMesh triangle_sequence() {
  KeyframeMesh k;
  k.shapes = {polygon({0, 0, 1, 0, 0, 1}), polygon({0, 0, 2, 0, 0, 2}),
              polygon({0, 0, 3, 0, 0, 3})};
  k.triangles.resize(1, 3);
  k.triangles << 0, 1, 2;
  k.boundary = {0, 1, 2};
  k.num_input_vertices = 3;
  return k;
}

}  // namespace morphkit::test
