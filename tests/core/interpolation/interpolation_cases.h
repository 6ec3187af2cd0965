// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Compatible meshes for the interpolation tests: a bar bent through 270 degrees, corpus pairs and
/// rigid rotations, each triangulated by compatible_triangulation().
#include <cmath>
#include <string>

#include "core/triangulation/check_helpers.h"
#include "core/triangulation/compatible_triangulation.h"

namespace morphkit::test {

/// A 10 by 1 bar (n samples per long side, counter-clockwise) and the same bar bent along a
/// circular arc through `degrees` (inner radius 1.5), starting in the direction of the bar, so
/// that its far end turns by `degrees`; row i of both corresponds.
inline std::pair<Points2, Points2> bent_bar(int n, double degrees) {
  const double length = 10, width = 1, inner = 1.5, turn = degrees * 3.14159265358979323846 / 180;
  Points2 P(2 * n, 2), Q(2 * n, 2);
  for (int i = 0; i < 2 * n; ++i) {
    const bool bottom = i < n;
    const double x = length * (bottom ? i : 2 * n - 1 - i) / (n - 1);
    const double y = bottom ? 0 : width;
    P.row(i) << x, y;
    // Radius decreasing with y keeps the orientation (counter-clockwise stays counter-clockwise).
    const double r = inner + width - y, a = turn * x / length - 3.14159265358979323846 / 2;
    Q.row(i) << r * std::cos(a), r * std::sin(a);
  }
  return {P, Q};
}

inline CompatibleMesh triangulated(const Points2& P, const Points2& Q) {
  return compatible_triangulation(P, Q);
}

inline CompatibleMesh corpus_mesh(const std::string& name) {
  for (const CorpusCase& c :
       read_corpus(std::string(MORPHKIT_TESTDATA_DIR) + "/polygons/corpus.txt")) {
    if (c.name == name) return compatible_triangulation(c.source, c.target);
  }
  throw std::runtime_error("no corpus case " + name);
}

}  // namespace morphkit::test
