// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/triangulation/link_path_splits.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <unordered_map>

#include "core/geometry/pi.h"
#include "core/geometry/polygon_angles.h"
#include "core/triangulation/chord_clearance.h"
#include "core/triangulation/link_path.h"
#include "core/triangulation/optimal_pair_triangulation.h"

namespace morphkit {
namespace {

// How many chords are tried for a link path before settling for the best found so far.
constexpr int kLinkChordTrials = 48;
// Chords tried, and links allowed, for a minimum-link path when no 2-link path exists.
constexpr int kGeneralChordTrials = 4;
constexpr int kMaxLinks = 64;
// How many of the best link paths are judged by whether their children need more Steiner points.
constexpr size_t kSolvedTrials = 4;

// A diagonal a-b of polygon `straight`, a the end with the smaller id.
struct Chord {
  bool sure_progress;
  double score;
  int straight, a, b;
};

// The Steiner points of a link path in both polygons: the bends in the path polygon, and the
// same fractions of the polyline length along the straight chord (eq. 3.2).
std::array<std::vector<Vec2>, 2> link_steiner(const SubPolygonPair& pair, int path, int a, int b,
                                              const std::vector<Vec2>& bends) {
  const int straight = 1 - path;
  const auto& x = pair.polygon(path);
  const auto& y = pair.polygon(straight);
  std::vector<double> along{0.0};
  Vec2 prev = x[a];
  for (const Vec2& p : bends) {
    along.push_back(along.back() + (p - prev).norm());
    prev = p;
  }
  const double total = along.back() + (x[b] - prev).norm();
  std::array<std::vector<Vec2>, 2> out;
  out[path] = bends;
  for (size_t k = 0; k < bends.size(); ++k) {
    const double t = along[k + 1] / total;
    out[straight].push_back((1.0 - t) * y[a] + t * y[b]);
  }
  return out;
}

// Clearance of a link path split: its chord in the straight polygon and each of its links.
double path_clearance(const SubPolygonPair& pair, const Chord& ch, const std::vector<Vec2>& bends) {
  const auto& y = pair.polygon(ch.straight);
  const auto& x = pair.polygon(1 - ch.straight);
  double m = chord_clearance(y, y[ch.a], y[ch.b], ch.a, ch.b);
  double total = 0.0;
  std::vector<Vec2> line{x[ch.a]};
  line.insert(line.end(), bends.begin(), bends.end());
  line.push_back(x[ch.b]);
  for (size_t i = 0; i + 1 < line.size(); ++i) total += (line[i + 1] - line[i]).norm();
  for (size_t i = 0; i + 1 < line.size(); ++i) {
    const double c = chord_clearance(x, line[i], line[i + 1], i == 0 ? ch.a : -1,
                                     i + 2 == line.size() ? ch.b : -1);
    m = std::min(m, c * (line[i + 1] - line[i]).norm() / total);
  }
  return m;
}

// Vertices of the children of a link-path split that have Steiner-free solutions.
int solved_children(const SubPolygonPair& pair, const PairSplit& split) {
  int solved = 0;
  for (int side = 0; side < 2; ++side) {
    std::vector<Vec2> child[2];
    for (int s = 0; s < 2; ++s) {
      const auto& poly = pair.polygon(s);
      const int n = static_cast<int>(poly.size());
      const int from = side == 0 ? split.a : split.b, to = side == 0 ? split.b : split.a;
      for (int i = from;; i = (i + 1) % n) {
        child[s].push_back(poly[i]);
        if (i == to) break;
      }
      const auto& steiner = split.steiner[s];
      if (side == 0)
        child[s].insert(child[s].end(), steiner.rbegin(), steiner.rend());
      else
        child[s].insert(child[s].end(), steiner.begin(), steiner.end());
    }
    const int m = static_cast<int>(child[0].size());
    const SteinerFreeTable t(child[0], child[1], PolygonVisibility(child[0]),
                             PolygonVisibility(child[1]));
    if (t.solvable(0, m - 1)) solved += m;
  }
  return solved;
}

// The diagonals of either polygon with one end reflex in either, best first, each once.
std::vector<Chord> ranked_chords(const SubPolygonPair& pair) {
  const int n = pair.size();
  const auto& ids = pair.ids();
  const int fewest = std::min(pair.reflex_count(0), pair.reflex_count(1));
  auto resolves = [&](int s, int v, int w) {
    if (!pair.is_reflex(s, v)) return false;
    const auto& poly = pair.polygon(s);
    const Vec2 d = poly[w] - poly[v];
    const Vec2 next = poly[(v + 1) % n] - poly[v];
    const Vec2 prev = poly[(v + n - 1) % n] - poly[v];
    return ccw_angle(next, d) < kPi - kFlatAngleTolerance &&
           ccw_angle(d, prev) < kPi - kFlatAngleTolerance;
  };
  auto adjacent = [&](int a, int b) { return (a + 1) % n == b || (b + 1) % n == a; };
  std::vector<Chord> chords;
  for (int s = 0; s < 2; ++s) {
    const auto& poly = pair.polygon(s);
    const bool fewer = pair.reflex_count(s) == fewest;
    for (int a : pair.candidates()) {
      for (int b : pair.sight_lines(s, a)) {
        if (adjacent(a, b)) continue;
        const double score = std::min(split_angle(poly, a, poly[b] - poly[a]),
                                      split_angle(poly, b, poly[a] - poly[b]));
        if (!(score > kMinSplitAngle)) continue;
        const bool sure = fewer && (resolves(s, a, b) || resolves(s, b, a));
        if (ids[a] < ids[b])
          chords.push_back({sure, score, s, a, b});
        else
          chords.push_back({sure, score, s, b, a});
      }
    }
  }
  std::sort(chords.begin(), chords.end(), [&](const Chord& x, const Chord& y) {
    if (x.sure_progress != y.sure_progress) return x.sure_progress;
    if (x.score != y.score) return x.score > y.score;
    const auto kx = pair.chord_key(x.a, x.b);
    const auto ky = pair.chord_key(y.a, y.b);
    if (kx != ky) return kx < ky;
    return x.straight < y.straight;
  });
  chords.erase(std::unique(chords.begin(), chords.end(),
                           [](const Chord& x, const Chord& y) {
                             return x.straight == y.straight && x.a == y.a && x.b == y.b;
                           }),
               chords.end());
  return chords;
}

}  // namespace

std::vector<PairSplit> link_path_splits(const SubPolygonPair& pair, bool judge_children) {
  const int n = pair.size();
  const std::vector<Chord> chords = ranked_chords(pair);
  std::unordered_map<int, CandidateBits> seen[2];
  auto sight = [&](int s, int v) -> const CandidateBits& {
    auto it = seen[s].find(v);
    if (it == seen[s].end())
      it = seen[s].emplace(v, pair.visibility(s).candidates_visible_from_vertex(v)).first;
    return it->second;
  };
  // A split without the reflex guarantee must at least leave both children smaller.
  auto shrinks = [&](const PairSplit& c) {
    const int bends = static_cast<int>(c.steiner[c.path_polygon].size());
    return (c.b - c.a + n) % n + 1 + bends < n && (c.a - c.b + n) % n + 1 + bends < n;
  };
  std::vector<PairSplit> splits;
  auto consider = [&](const Chord& ch, const LinkPath& lp, int links) {
    if (!lp.found()) return;
    const int path = 1 - ch.straight;
    PairSplit c;
    c.score = std::min({ch.score, lp.quality, path_clearance(pair, ch, lp.bends)});
    c.a = ch.a, c.b = ch.b, c.path_polygon = path;
    c.steiner = link_steiner(pair, path, ch.a, ch.b, lp.bends);
    c.links = links;
    c.sure_progress = ch.sure_progress;
    if (c.score > kMinSplitAngle && (c.sure_progress || shrinks(c))) splits.push_back(std::move(c));
  };
  for (size_t i = 0; i < chords.size() && i < static_cast<size_t>(kLinkChordTrials); ++i) {
    const Chord& ch = chords[i];
    const int path = 1 - ch.straight;
    consider(ch,
             best_two_link_path(pair.polygon(path), pair.visibility(path), ch.a, ch.b,
                                sight(path, ch.a), sight(path, ch.b)),
             2);
  }
  if (splits.empty()) {
    for (size_t i = 0; i < chords.size() && i < static_cast<size_t>(kGeneralChordTrials); ++i) {
      const Chord& ch = chords[i];
      const int path = 1 - ch.straight;
      const LinkPath lp =
          find_link_path(pair.polygon(path), pair.visibility(path), ch.a, ch.b, kMaxLinks);
      consider(ch, lp, static_cast<int>(lp.bends.size()) + 1);
    }
  }
  // Among the best link paths, prefer those whose children need no further Steiner points.
  auto better = [&](const PairSplit& x, const PairSplit& y) { return ranks_before(x, y, pair); };
  std::sort(splits.begin(), splits.end(), better);
  if (judge_children) {
    for (size_t i = 0; i < splits.size() && i < kSolvedTrials; ++i)
      splits[i].solved = solved_children(pair, splits[i]);
    std::sort(splits.begin(), splits.begin() + std::min(splits.size(), kSolvedTrials), better);
  }
  return splits;
}

}  // namespace morphkit
