// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/triangulation/link_path.h"

#include <algorithm>
#include <limits>

#include "core/geometry/polygon_angles.h"

namespace morphkit {
namespace {

bool test_bit(const CandidateBits& b, int i) { return (b[i >> 6] >> (i & 63)) & 1u; }

template <class F>
void for_each_bit(const CandidateBits& b, F&& f) {
  for (size_t w = 0; w < b.size(); ++w) {
    std::uint64_t word = b[w];
    while (word) {
      const int bit = __builtin_ctzll(word);
      f(static_cast<int>(w * 64 + bit));
      word &= word - 1;
    }
  }
}

// Quality of the path from..bends..to: its smallest angle (at both ends against the boundary, and
// at each bend), but no more than its shortest link as a fraction of its length, since the chord
// of the other polygon is cut in the same proportions (eq. 3.2) and a short piece there makes
// slivers as surely as a small angle does.
double path_quality(const std::vector<Vec2>& poly, int from, int to,
                    const std::vector<Vec2>& bends) {
  double m = std::min(split_angle(poly, from, bends.front() - poly[from]),
                      split_angle(poly, to, bends.back() - poly[to]));
  double total = 0.0, shortest = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i <= bends.size(); ++i) {
    const Vec2& a = i == 0 ? poly[from] : bends[i - 1];
    const Vec2& b = i == bends.size() ? poly[to] : bends[i];
    total += (b - a).norm();
    shortest = std::min(shortest, (b - a).norm());
    if (i < bends.size()) {
      const Vec2& c = i + 1 == bends.size() ? poly[to] : bends[i + 1];
      m = std::min(m, angle_between(a - b, c - b));
    }
  }
  return std::min(m, shortest / total);
}

bool segments_cross(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  const double d1 = orient2(a, b, c), d2 = orient2(a, b, d);
  const double d3 = orient2(c, d, a), d4 = orient2(c, d, b);
  return ((d1 > 0) != (d2 > 0) || d1 == 0 || d2 == 0) &&
         ((d3 > 0) != (d4 > 0) || d3 == 0 || d4 == 0);
}

bool polyline_is_simple(const std::vector<Vec2>& pts) {
  for (size_t i = 0; i + 1 < pts.size(); ++i)
    for (size_t j = i + 2; j + 1 < pts.size(); ++j)
      if (segments_cross(pts[i], pts[i + 1], pts[j], pts[j + 1])) return false;
  return true;
}

}  // namespace

LinkPath best_two_link_path(const std::vector<Vec2>& polygon, const PolygonVisibility& visibility,
                            int from, int to, const CandidateBits& seen_from,
                            const CandidateBits& seen_to) {
  LinkPath best;
  CandidateBits both(seen_from.size());
  for (size_t w = 0; w < both.size(); ++w) both[w] = seen_from[w] & seen_to[w];
  for_each_bit(both, [&](int c) {
    const std::vector<Vec2> bends{visibility.candidates()[c]};
    const double a = path_quality(polygon, from, to, bends);
    if (a > best.quality) best = {bends, a};
  });
  return best;
}

LinkPath find_link_path(const std::vector<Vec2>& polygon, const PolygonVisibility& visibility,
                        int from, int to, int max_links) {
  const CandidateBits seen_to = visibility.candidates_visible_from_vertex(to);
  const int count = static_cast<int>(visibility.candidates().size());
  std::vector<int> parent(count, -2);  // -2 unreached, -1 reached straight from `from`
  std::vector<int> frontier;
  for_each_bit(visibility.candidates_visible_from_vertex(from), [&](int c) {
    parent[c] = -1;
    frontier.push_back(c);
  });
  for (int links = 2; links <= max_links && !frontier.empty(); ++links) {
    LinkPath best;
    for (int c : frontier) {
      if (!test_bit(seen_to, c)) continue;
      std::vector<Vec2> bends;
      for (int k = c; k >= 0; k = parent[k]) bends.push_back(visibility.candidates()[k]);
      std::reverse(bends.begin(), bends.end());
      std::vector<Vec2> line{polygon[from]};
      line.insert(line.end(), bends.begin(), bends.end());
      line.push_back(polygon[to]);
      if (!polyline_is_simple(line)) continue;
      const double a = path_quality(polygon, from, to, bends);
      if (a > best.quality) best = {bends, a};
    }
    if (best.found()) return best;
    std::vector<int> next;
    for (int c : frontier) {
      for_each_bit(visibility.candidates_visible_from_candidate(c), [&](int d) {
        if (parent[d] != -2) return;
        parent[d] = c;
        next.push_back(d);
      });
    }
    frontier = std::move(next);
  }
  return {};
}

}  // namespace morphkit
