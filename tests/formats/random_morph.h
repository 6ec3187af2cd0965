// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Morphs for the morph-output tests (JSON frames, OBJ, glTF, rotation picture): a seeded random
/// one, 6 vertices fanned into 4 triangles with frames at t = 0, 0.1, 1/3, 1, and a still one.
#include <random>

#include "formats/json_morph_frames.h"

namespace morphkit::test {

/// With `optional_fields`, every frame has rotations and the mesh a depth layer.
inline MorphFrames random_morph(unsigned seed, bool optional_fields) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1e3, 1e3);
  MorphFrames m;
  const int n = 6;
  m.source.resize(n, 2);
  m.target.resize(n, 2);
  for (int i = 0; i < n; ++i) {
    m.source.row(i) << u(rng), u(rng) * 1e-9;
    m.target.row(i) << u(rng) / 3, -0.0;
  }
  m.triangles.resize(4, 3);
  m.triangles << 0, 1, 2, 0, 2, 3, 0, 3, 4, 0, 4, 5;
  for (double t : {0.0, 0.1, 1.0 / 3, 1.0}) {
    MorphFrame f{t, (1 - t) * m.source + t * m.target, {}};
    if (optional_fields) f.rotations = Eigen::VectorXd::Constant(4, t * 4.1);
    m.frames.push_back(f);
  }
  if (optional_fields) m.layers.depth = Eigen::VectorXd::LinSpaced(4, 0, 1);
  return m;
}

/// The counter-clockwise triangle (0, 0), (1, 0), (0, 1), unmoved in `frames` frames at
/// t = k / (frames - 1) (0 for one frame), without rotations.
inline MorphFrames still_triangle(int frames) {
  MorphFrames m;
  m.source.resize(3, 2);
  m.source << 0, 0, 1, 0, 0, 1;
  m.target = m.source;
  m.triangles.resize(1, 3);
  m.triangles << 0, 1, 2;
  for (int k = 0; k < frames; ++k) {
    m.frames.push_back({frames > 1 ? k / (frames - 1.0) : 0.0, m.source, {}});
  }
  return m;
}

}  // namespace morphkit::test
