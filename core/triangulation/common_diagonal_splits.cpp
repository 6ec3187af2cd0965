// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/triangulation/common_diagonal_splits.h"

#include <algorithm>
#include <iterator>

#include "core/geometry/polygon_angles.h"
#include "core/triangulation/chord_clearance.h"

namespace morphkit {
namespace {

// How many of the best common diagonals by angle are also judged by clearance.
constexpr size_t kClearanceTrials = 16;

}  // namespace

std::vector<PairSplit> common_diagonal_splits(const SubPolygonPair& pair,
                                              const SteinerFreeTable* table) {
  const int n = pair.size();
  auto chord_score = [&](int s, int a, int b) {
    const auto& poly = pair.polygon(s);
    return std::min(split_angle(poly, a, poly[b] - poly[a]),
                    split_angle(poly, b, poly[a] - poly[b]));
  };
  auto adjacent = [&](int a, int b) { return (a + 1) % n == b || (b + 1) % n == a; };
  auto better = [&](const PairSplit& x, const PairSplit& y) { return ranks_before(x, y, pair); };
  const auto& ids = pair.ids();
  std::vector<PairSplit> splits;
  for (int a : pair.candidates()) {
    const auto& s0 = pair.sight_lines(0, a);
    const auto& s1 = pair.sight_lines(1, a);
    std::vector<int> common;
    std::set_intersection(s0.begin(), s0.end(), s1.begin(), s1.end(), std::back_inserter(common));
    for (int b : common) {
      if (adjacent(a, b)) continue;
      PairSplit c;
      // Chords are taken from their end with the smaller vertex id, so that the result does not
      // depend on which end found them (nor on which polygon is the source).
      c.a = ids[a] < ids[b] ? a : b;
      c.b = ids[a] < ids[b] ? b : a;
      c.score = std::min(chord_score(0, a, b), chord_score(1, a, b));
      if (table) {
        if (table->solvable(c.a, c.b)) c.solved = std::max(c.solved, (c.b - c.a + n) % n + 1);
        if (table->solvable(c.b, c.a)) c.solved = std::max(c.solved, (c.a - c.b + n) % n + 1);
      }
      if (c.score > kMinSplitAngle) splits.push_back(c);
    }
  }
  std::sort(splits.begin(), splits.end(), better);
  if (splits.size() > kClearanceTrials) splits.resize(kClearanceTrials);
  for (PairSplit& c : splits)
    for (int s = 0; s < 2; ++s) {
      const auto& poly = pair.polygon(s);
      c.score = std::min(c.score, chord_clearance(poly, poly[c.a], poly[c.b], c.a, c.b));
    }
  std::sort(splits.begin(), splits.end(), better);
  return splits;
}

}  // namespace morphkit
