// SPDX-License-Identifier: GPL-3.0-or-later
// Compatible triangulation by compatible decomposition (thesis ch. 3, Algorithm 3.1).
#include "core/triangulation/compatible_triangulation.h"

#include <algorithm>
#include <exception>
#include <limits>
#include <cmath>
#include <memory>
#include <optional>
#include <string>
#include <unordered_map>

#include "core/errors.h"
#include "core/geometry/pi.h"
#include "core/geometry/polygon_angles.h"
#include "core/geometry/validate_polygon.h"
#include "core/triangulation/convex_pair_triangulation.h"
#include "core/triangulation/link_path.h"
#include "core/triangulation/optimal_pair_triangulation.h"
#include "core/triangulation/overlay_pair_triangulation.h"
#include "core/triangulation/polygon_visibility.h"

namespace morphkit {
namespace {

// Splits whose smallest created angle is below this (radians) are numerically unsafe: rejected.
constexpr double kMinSplitAngle = 1e-11;
// How many chords are tried for a link path before settling for the best found so far.
constexpr int kLinkChordTrials = 48;
constexpr int kMaxLinks = 64;
// How many of the best common diagonals by angle are also judged by clearance.
constexpr size_t kClearanceTrials = 16;
// How many of the best link paths are judged by whether their children need more Steiner points.
constexpr size_t kSolvedTrials = 4;
// Alternatives tried per sub-polygon pair when a subtree fails, and the total retry budget.
constexpr size_t kAlternatives = 4;
constexpr int kMaxRetries = 2000;

using VisibilityLists = std::unordered_map<int, std::vector<int>>;  // global id -> visible ids

// A pair of corresponding sub-polygons (same global vertex ids, counter-clockwise in both).
struct Node {
  std::vector<int> ids;
  // Per polygon (0 source, 1 target): for each vertex that may be reflex, the vertices it sees.
  // Inherited by the children of a diagonal split (a straight segment cannot cross the diagonal
  // twice); recomputed after a link-path split.
  std::optional<VisibilityLists> vis[2];
};

struct Split {
  double score = -1.0;
  int a = -1, b = -1;        // local indices of the chord's ends
  int path_polygon = -1;     // -1: a diagonal of both; else the polygon that gets the link path
  std::vector<Vec2> bends;   // link path bends in path_polygon
  int links = 1;
  int progress = 0;          // 0: guaranteed to reduce the reflex count (see plan_node), 1: not
  int solved = 0;            // vertices of children that have a Steiner-free solution
};

class Decomposer {
public:
  Decomposer(const Points2& P, const Points2& Q, const CompatibleTriangulationOptions& options,
             CompatibleTriangulationStats& stats)
      : options_(options), stats_(stats) {
    for (Eigen::Index i = 0; i < P.rows(); ++i) {
      pos_[0].emplace_back(P(i, 0), P(i, 1));
      pos_[1].emplace_back(Q(i, 0), Q(i, 1));
    }
    input_count_ = static_cast<int>(P.rows());
  }

  void run() {
    Node root;
    for (int i = 0; i < input_count_; ++i) root.ids.push_back(i);
    solve(root);
  }

  const std::vector<Vec2>& positions(int s) const { return pos_[s]; }
  const std::vector<std::array<int, 3>>& triangles() const { return tris_; }

private:
  std::vector<Vec2> local(const Node& node, int s) const {
    std::vector<Vec2> out;
    out.reserve(node.ids.size());
    for (int g : node.ids) out.push_back(pos_[s][g]);
    return out;
  }

  // A node's ranked ways to split, or none when it was finished as a leaf.
  struct Plan {
    std::vector<Vec2> poly[2];
    std::vector<Split> splits;
  };

  // Depth first. When a subtree fails (a degenerate leaf, a sub-polygon that cannot be split),
  // everything it added is rolled back and the node's next-best split is tried.
  void solve(Node& node) {
    Plan plan;
    plan.poly[0] = local(node, 0);
    plan.poly[1] = local(node, 1);
    if (plan_node(node, plan)) return;
    std::exception_ptr failure;
    for (size_t i = 0; i < plan.splits.size() && i < kAlternatives; ++i) {
      const size_t vertices = pos_[0].size(), triangles = tris_.size();
      const CompatibleTriangulationStats stats = stats_;
      try {
        const Split& split = plan.splits[i];
        std::vector<Node> children;
        if (split.path_polygon < 0) {
          ++stats_.common_diagonal_splits;
          children = split_by_diagonal(node, split.a, split.b);
        } else {
          ++stats_.link_path_splits;
          children = split_by_link_path(node, plan.poly, split);
        }
        for (Node& child : children) solve(child);
        return;
      } catch (const std::exception&) {
        failure = std::current_exception();
        pos_[0].resize(vertices);
        pos_[1].resize(vertices);
        tris_.resize(triangles);
        stats_ = stats;
        if (++retries_ > kMaxRetries) throw;
      }
    }
    // Nothing splits this pair (or every split failed below): the overlay always works.
    try {
      emit_pair(node.ids, overlay_pair_triangulation(plan.poly[0], plan.poly[1]), 0);
      ++stats_.leaves;
      ++stats_.overlay_leaves;
      return;
    } catch (const SolverError&) {
      if (!failure) throw;
    }
    if (failure) std::rethrow_exception(failure);
    throw SolverError("compatible triangulation: no diagonal or link path splits a sub-polygon pair of " +
                      std::to_string(node.ids.size()) + " vertices");
  }

  // Emits the node as a leaf and returns true, or fills plan.splits (best first) and returns false.
  bool plan_node(Node& node, Plan& plan) {
    const int n = static_cast<int>(node.ids.size());
    auto& poly = plan.poly;
    std::vector<double> angle[2];
    bool has_reflex[2] = {false, false};
    for (int s = 0; s < 2; ++s) {
      for (int i = 0; i < n; ++i) {
        angle[s].push_back(interior_angle(poly[s], i));
        has_reflex[s] = has_reflex[s] || is_reflex_angle(angle[s].back());
      }
    }
    std::vector<int> candidates;  // local vertices reflex in either polygon
    for (int i = 0; i < n; ++i)
      if (is_reflex_angle(angle[0][i]) || is_reflex_angle(angle[1][i])) candidates.push_back(i);

    // Sight lines: of every vertex when the Steiner-free table is built, else of the candidates;
    // inherited through diagonal splits, so most nodes walk their triangulation for few vertices.
    const bool tabulate = n <= options_.optimal_max_vertices && n > 3;
    std::unique_ptr<PolygonVisibility> walker[2];
    for (int s = 0; s < 2; ++s) {
      if (!node.vis[s]) node.vis[s].emplace();
      auto need = [&](int i) {
        if (node.vis[s]->count(node.ids[i])) return;
        std::vector<int> seen;
        for (int j : walker_for(s, poly, walker)->visible_vertices(i)) seen.push_back(node.ids[j]);
        std::sort(seen.begin(), seen.end());
        (*node.vis[s])[node.ids[i]] = std::move(seen);
      };
      if (tabulate)
        for (int i = 0; i < n; ++i) need(i);
      else
        for (int i : candidates) need(i);
    }
    std::unordered_map<int, int> local_of;
    for (int i = 0; i < n; ++i) local_of[node.ids[i]] = i;

    std::optional<SteinerFreeTable> table;  // Steiner-free solutions of the node's sub-polygons
    if (tabulate) {
      std::vector<std::vector<int>> seen[2];
      for (int s = 0; s < 2; ++s) {
        seen[s].resize(n);
        for (int i = 0; i < n; ++i)
          for (int g : node.vis[s]->at(node.ids[i])) seen[s][i].push_back(local_of.at(g));
      }
      table.emplace(poly[0], poly[1], seen[0], seen[1]);
      if (table->solvable(0, n - 1)) {
        ++stats_.leaves;
        ++stats_.optimal_leaves;
        emit_triangles(node.ids, table->triangles(0, n - 1));
        return true;
      }
    }
    if (!has_reflex[0] || !has_reflex[1]) {
      try {
        emit_leaf(node, poly, !has_reflex[0], !has_reflex[1]);
        return true;
      } catch (const SolverError&) {
        return false;  // no splits planned: solve() falls back to the overlay
      }
    }

    auto chord_score = [&](int s, int a, int b) {
      return std::min(split_angle(poly[s], a, poly[s][b] - poly[s][a]),
                      split_angle(poly[s], b, poly[s][a] - poly[s][b]));
    };
    auto adjacent = [&](int a, int b) { return (a + 1) % n == b || (b + 1) % n == a; };
    auto better = [&](const Split& x, const Split& y) {  // is x better than y? (symmetric ties)
      if (x.progress != y.progress) return x.progress < y.progress;
      if (x.links != y.links) return x.links < y.links;
      if (x.solved != y.solved) return x.solved > y.solved;
      if (x.score != y.score) return x.score > y.score;
      const auto kx = std::minmax(node.ids[x.a], node.ids[x.b]);
      const auto ky = std::minmax(node.ids[y.a], node.ids[y.b]);
      return kx < ky;
    };

    // Common valid diagonals (eq. 3.1): visible in both polygons, one end reflex in either. The
    // best few by angle are then also judged by their clearance from the other vertices.
    std::vector<Split> common_splits;
    for (int a : candidates) {
      const auto& s0 = node.vis[0]->at(node.ids[a]);
      const auto& s1 = node.vis[1]->at(node.ids[a]);
      std::vector<int> common;
      std::set_intersection(s0.begin(), s0.end(), s1.begin(), s1.end(), std::back_inserter(common));
      for (int g : common) {
        const int b = local_of.at(g);
        if (adjacent(a, b)) continue;
        Split c;
        // Chords are taken from their end with the smaller vertex id, so that the result does not
        // depend on which end found them (nor on which polygon is the source).
        c.a = node.ids[a] < node.ids[b] ? a : b;
        c.b = node.ids[a] < node.ids[b] ? b : a;
        c.score = std::min(chord_score(0, a, b), chord_score(1, a, b));
        if (table) {
          if (table->solvable(c.a, c.b)) c.solved = std::max(c.solved, (c.b - c.a + n) % n + 1);
          if (table->solvable(c.b, c.a)) c.solved = std::max(c.solved, (c.a - c.b + n) % n + 1);
        }
        if (c.score > kMinSplitAngle) common_splits.push_back(c);
      }
    }
    std::sort(common_splits.begin(), common_splits.end(), better);
    if (common_splits.size() > kClearanceTrials) common_splits.resize(kClearanceTrials);
    for (Split& c : common_splits)
      for (int s = 0; s < 2; ++s)
        c.score = std::min(c.score, clearance(poly[s], poly[s][c.a], poly[s][c.b], c.a, c.b));
    std::sort(common_splits.begin(), common_splits.end(), better);
    if (!common_splits.empty()) {
      plan.splits = std::move(common_splits);
      return false;
    }

    // No common diagonal: a chord of one polygon and a link path in the other (eq. 3.2).
    // Progress: a chord in the polygon with fewer reflex vertices that resolves a reflex vertex
    // there (both parts of its angle below pi) leaves each child with fewer reflex vertices in
    // that polygon, so min(reflex of source, reflex of target) falls with every such split and the
    // recursion ends (link paths add reflex bends to the other polygon only). Such chords rank
    // first; others are a fallback.
    int reflex_count[2] = {0, 0};
    for (int s = 0; s < 2; ++s)
      for (int i = 0; i < n; ++i) reflex_count[s] += is_reflex_angle(angle[s][i]);
    const int fewest = std::min(reflex_count[0], reflex_count[1]);
    auto resolves = [&](int s, int v, int w) {
      if (!is_reflex_angle(angle[s][v])) return false;
      const Vec2 d = poly[s][w] - poly[s][v];
      const Vec2 next = poly[s][(v + 1) % n] - poly[s][v];
      const Vec2 prev = poly[s][(v + n - 1) % n] - poly[s][v];
      return ccw_angle(next, d) < kPi - kFlatAngleTolerance && ccw_angle(d, prev) < kPi - kFlatAngleTolerance;
    };
    struct Chord {
      int progress;
      double score;
      int straight, a, b;
    };
    std::vector<Chord> chords;
    for (int s = 0; s < 2; ++s) {
      for (int a : candidates) {
        for (int g : node.vis[s]->at(node.ids[a])) {
          const int b = local_of.at(g);
          if (adjacent(a, b)) continue;
          const double score = chord_score(s, a, b);
          if (!(score > kMinSplitAngle)) continue;
          const int progress =
              reflex_count[s] == fewest && (resolves(s, a, b) || resolves(s, b, a)) ? 0 : 1;
          if (node.ids[a] < node.ids[b])
            chords.push_back({progress, score, s, a, b});
          else
            chords.push_back({progress, score, s, b, a});
        }
      }
    }
    std::sort(chords.begin(), chords.end(), [&](const Chord& x, const Chord& y) {
      if (x.progress != y.progress) return x.progress < y.progress;
      if (x.score != y.score) return x.score > y.score;
      const auto kx = std::minmax(node.ids[x.a], node.ids[x.b]);
      const auto ky = std::minmax(node.ids[y.a], node.ids[y.b]);
      if (kx != ky) return kx < ky;
      return x.straight < y.straight;
    });
    chords.erase(std::unique(chords.begin(), chords.end(),
                             [](const Chord& x, const Chord& y) {
                               return x.straight == y.straight && x.a == y.a && x.b == y.b;
                             }),
                 chords.end());
    std::unordered_map<int, CandidateBits> seen[2];
    auto sight = [&](int s, int v) -> const CandidateBits& {
      auto it = seen[s].find(v);
      if (it == seen[s].end()) it = seen[s].emplace(v, walker_for(s, poly, walker)->candidates_visible_from_vertex(v)).first;
      return it->second;
    };
    // A split without the reflex guarantee must at least leave both children smaller.
    auto shrinks = [&](const Split& c) {
      const int bends = static_cast<int>(c.bends.size());
      return (c.b - c.a + n) % n + 1 + bends < n && (c.a - c.b + n) % n + 1 + bends < n;
    };
    int tried = 0;
    for (const Chord& ch : chords) {
      if (tried >= kLinkChordTrials) break;
      ++tried;
      const int path = 1 - ch.straight;
      const LinkPath lp = best_two_link_path(poly[path], *walker_for(path, poly, walker), ch.a, ch.b,
                                             sight(path, ch.a), sight(path, ch.b));
      if (!lp.found()) continue;
      Split c{std::min({ch.score, lp.quality, path_clearance(poly, ch, lp.bends)}), ch.a, ch.b, path,
              lp.bends, 2, ch.progress};
      if (c.score > kMinSplitAngle && (c.progress == 0 || shrinks(c))) plan.splits.push_back(c);
    }
    if (plan.splits.empty()) {
      tried = 0;
      for (const Chord& ch : chords) {
        if (tried >= 4) break;
        ++tried;
        const int path = 1 - ch.straight;
        const LinkPath lp =
            find_link_path(poly[path], *walker_for(path, poly, walker), ch.a, ch.b, kMaxLinks);
        if (!lp.found()) continue;
        Split c{std::min({ch.score, lp.quality, path_clearance(poly, ch, lp.bends)}), ch.a, ch.b, path, lp.bends,
                static_cast<int>(lp.bends.size()) + 1, ch.progress};
        if (c.score > kMinSplitAngle && (c.progress == 0 || shrinks(c))) plan.splits.push_back(c);
      }
    }
    // Among the best link paths, prefer those whose children need no further Steiner points.
    std::sort(plan.splits.begin(), plan.splits.end(), better);
    if (n <= options_.optimal_max_vertices) {
      for (size_t i = 0; i < plan.splits.size() && i < kSolvedTrials; ++i)
        plan.splits[i].solved = solved_children(poly, plan.splits[i]);
      std::sort(plan.splits.begin(), plan.splits.begin() + std::min(plan.splits.size(), kSolvedTrials),
                better);
    }
    return false;
  }

  // Vertices of the children of a link-path split that have Steiner-free solutions.
  int solved_children(const std::vector<Vec2> (&poly)[2], const Split& split) const {
    const auto steiner = link_steiner(poly, split);
    int solved = 0;
    for (int side = 0; side < 2; ++side) {
      std::vector<Vec2> child[2];
      for (int s = 0; s < 2; ++s) {
        const int n = static_cast<int>(poly[s].size());
        const int from = side == 0 ? split.a : split.b, to = side == 0 ? split.b : split.a;
        for (int i = from;; i = (i + 1) % n) {
          child[s].push_back(poly[s][i]);
          if (i == to) break;
        }
        if (side == 0)
          child[s].insert(child[s].end(), steiner[s].rbegin(), steiner[s].rend());
        else
          child[s].insert(child[s].end(), steiner[s].begin(), steiner[s].end());
      }
      const int m = static_cast<int>(child[0].size());
      const SteinerFreeTable t(child[0], child[1], PolygonVisibility(child[0]), PolygonVisibility(child[1]));
      if (t.solvable(0, m - 1)) solved += m;
    }
    return solved;
  }

  // The Steiner points of a link-path split in both polygons: the bends in the path polygon, and
  // the same fractions of the polyline length along the straight chord (eq. 3.2).
  static std::array<std::vector<Vec2>, 2> link_steiner(const std::vector<Vec2> (&poly)[2],
                                                       const Split& split) {
    const int path = split.path_polygon, straight = 1 - path;
    std::vector<double> along{0.0};
    Vec2 prev = poly[path][split.a];
    for (const Vec2& p : split.bends) {
      along.push_back(along.back() + (p - prev).norm());
      prev = p;
    }
    const double total = along.back() + (poly[path][split.b] - prev).norm();
    std::array<std::vector<Vec2>, 2> out;
    out[path] = split.bends;
    for (size_t k = 0; k < split.bends.size(); ++k) {
      const double t = along[k + 1] / total;
      out[straight].push_back((1.0 - t) * poly[straight][split.a] + t * poly[straight][split.b]);
    }
    return out;
  }

  // Smallest distance from segment p-q to a vertex of `poly` other than skip_a and skip_b, as a
  // fraction of the segment's length: a chord that grazes a vertex leaves a sliver behind.
  static double clearance(const std::vector<Vec2>& poly, const Vec2& p, const Vec2& q, int skip_a,
                          int skip_b) {
    const Vec2 d = q - p;
    const double len2 = d.squaredNorm();
    double m = std::numeric_limits<double>::infinity();
    for (int k = 0; k < static_cast<int>(poly.size()); ++k) {
      if (k == skip_a || k == skip_b) continue;
      const double t = std::clamp((poly[k] - p).dot(d) / len2, 0.0, 1.0);
      m = std::min(m, (poly[k] - p - t * d).squaredNorm());
    }
    return std::sqrt(m / len2);
  }

  // Clearance of a link path split: its chord in the straight polygon and each of its links.
  template <class Chord>
  static double path_clearance(const std::vector<Vec2> (&poly)[2], const Chord& ch,
                               const std::vector<Vec2>& bends) {
    const auto& y = poly[ch.straight];
    const auto& x = poly[1 - ch.straight];
    double m = clearance(y, y[ch.a], y[ch.b], ch.a, ch.b);
    double total = 0.0;
    std::vector<Vec2> line{x[ch.a]};
    line.insert(line.end(), bends.begin(), bends.end());
    line.push_back(x[ch.b]);
    for (size_t i = 0; i + 1 < line.size(); ++i) total += (line[i + 1] - line[i]).norm();
    for (size_t i = 0; i + 1 < line.size(); ++i) {
      const double c = clearance(x, line[i], line[i + 1], i == 0 ? ch.a : -1,
                                 i + 2 == line.size() ? ch.b : -1);
      m = std::min(m, c * (line[i + 1] - line[i]).norm() / total);
    }
    return m;
  }

  static const PolygonVisibility* walker_for(int s, const std::vector<Vec2> (&poly)[2],
                                              std::unique_ptr<PolygonVisibility> (&walker)[2]) {
    if (!walker[s]) walker[s] = std::make_unique<PolygonVisibility>(poly[s]);
    return walker[s].get();
  }

  // The two cyclic chains a..b and b..a of the node.
  static std::vector<int> chain(const std::vector<int>& ids, int a, int b) {
    const int n = static_cast<int>(ids.size());
    std::vector<int> out;
    for (int i = a;; i = (i + 1) % n) {
      out.push_back(ids[i]);
      if (i == b) break;
    }
    return out;
  }

  std::vector<Node> split_by_diagonal(Node& node, int a, int b) {
    std::vector<Node> children(2);
    children[0].ids = chain(node.ids, a, b);
    children[1].ids = chain(node.ids, b, a);
    for (Node& child : children) {
      std::unordered_map<int, bool> member;
      for (int g : child.ids) member[g] = true;
      for (int s = 0; s < 2; ++s) {
        VisibilityLists lists;
        for (const auto& [g, seen] : *node.vis[s]) {
          if (!member.count(g)) continue;
          std::vector<int> kept;
          for (int h : seen)
            if (member.count(h)) kept.push_back(h);
          lists[g] = std::move(kept);
        }
        child.vis[s] = std::move(lists);
      }
    }
    return children;
  }

  std::vector<Node> split_by_link_path(const Node& node, const std::vector<Vec2> (&poly)[2],
                                       const Split& split) {
    const auto positions = link_steiner(poly, split);
    std::vector<int> steiner;
    for (size_t k = 0; k < split.bends.size(); ++k) {
      steiner.push_back(static_cast<int>(pos_[0].size()));
      pos_[0].push_back(positions[0][k]);
      pos_[1].push_back(positions[1][k]);
    }
    stats_.link_path_steiner += static_cast<int>(steiner.size());
    check_budget();
    std::vector<Node> children(2);
    children[0].ids = chain(node.ids, split.a, split.b);
    children[0].ids.insert(children[0].ids.end(), steiner.rbegin(), steiner.rend());
    children[1].ids = chain(node.ids, split.b, split.a);
    children[1].ids.insert(children[1].ids.end(), steiner.begin(), steiner.end());
    return children;
  }

  void emit_leaf(const Node& node, const std::vector<Vec2> (&poly)[2], bool convex0, bool convex1) {
    // Triangulate the non-convex member and map it onto the convex one. When both are convex,
    // try both ways and keep the one with the larger smallest angle (a symmetric choice).
    std::optional<PairTriangulation> best;
    int best_free = -1;
    double best_angle = -1.0;
    for (int free = 0; free < 2; ++free) {
      if (!(free == 0 ? convex1 : convex0)) continue;
      PairTriangulation t = triangulate_convex_pair(poly[free], poly[1 - free]);
      const double a = std::min(smallest_angle(t, poly[free], t.steiner_first),
                                smallest_angle(t, poly[1 - free], t.steiner_second));
      // Ties go to the smaller triangle list, so that the choice does not depend on which
      // polygon is the source.
      if (!best || a > best_angle || (a == best_angle && t.triangles < best->triangles)) {
        best = std::move(t);
        best_free = free;
        best_angle = a;
      }
    }
    emit_pair(node.ids, *best, best_free);
    ++stats_.leaves;
  }

  // Appends a sub-polygon pair's triangulation; `first` is the polygon (0 source, 1 target) whose
  // Steiner positions are pair.steiner_first.
  void emit_pair(const std::vector<int>& ids, const PairTriangulation& pair, int first) {
    std::vector<int> global = ids;
    for (size_t k = 0; k < pair.steiner_first.size(); ++k) {
      global.push_back(static_cast<int>(pos_[0].size()));
      pos_[first].push_back(pair.steiner_first[k]);
      pos_[1 - first].push_back(pair.steiner_second[k]);
    }
    stats_.interior_steiner += static_cast<int>(pair.steiner_first.size());
    check_budget();
    emit_triangles(global, pair.triangles);
  }

  void emit_triangles(const std::vector<int>& global, const std::vector<std::array<int, 3>>& tris) {
    for (const auto& t : tris) tris_.push_back({global[t[0]], global[t[1]], global[t[2]]});
    done_ += static_cast<int>(tris.size());
    if (options_.progress) options_.progress(std::min(1.0, double(done_) / std::max(1, input_count_ - 2)));
  }

  static double smallest_angle(const PairTriangulation& t, const std::vector<Vec2>& poly,
                               const std::vector<Vec2>& steiner) {
    const int n = static_cast<int>(poly.size());
    auto at = [&](int i) -> const Vec2& { return i < n ? poly[i] : steiner[i - n]; };
    double m = kPi;
    for (const auto& f : t.triangles)
      for (int k = 0; k < 3; ++k)
        m = std::min(m, angle_between(at(f[(k + 1) % 3]) - at(f[k]), at(f[(k + 2) % 3]) - at(f[k])));
    return m;
  }

  void check_budget() const {
    if (static_cast<int>(pos_[0].size()) - input_count_ > options_.max_steiner)
      throw SolverError("compatible triangulation: more than " + std::to_string(options_.max_steiner) +
                        " Steiner points needed (raise max_steiner)");
  }

  const CompatibleTriangulationOptions& options_;
  CompatibleTriangulationStats& stats_;
  std::vector<Vec2> pos_[2];
  std::vector<std::array<int, 3>> tris_;
  int input_count_ = 0;
  int done_ = 0;
  int retries_ = 0;
};

}  // namespace

CompatibleMesh compatible_triangulation(const Points2& P, const Points2& Q,
                                        const CompatibleTriangulationOptions& options,
                                        CompatibleTriangulationStats* stats) {
  validate_polygon(P, "source");
  validate_polygon(Q, "target");
  if (P.rows() != Q.rows())
    throw InvalidInput("source has " + std::to_string(P.rows()) + " vertices but target has " +
                       std::to_string(Q.rows()) + ": corresponding polygons need equal counts");
  const bool ccw_p = signed_area2(P) > 0, ccw_q = signed_area2(Q) > 0;
  if (ccw_p != ccw_q)
    throw InvalidInput(std::string("source is ") + (ccw_p ? "counter-clockwise" : "clockwise") +
                       " but target is " + (ccw_q ? "counter-clockwise" : "clockwise") +
                       ": corresponding vertices must run in the same direction");
  const int n = static_cast<int>(P.rows());
  // Work on counter-clockwise copies; internal vertex k is input vertex order[k].
  std::vector<int> order(n);
  for (int k = 0; k < n; ++k) order[k] = ccw_p ? k : n - 1 - k;
  Points2 Pc(n, 2), Qc(n, 2);
  for (int k = 0; k < n; ++k) {
    Pc.row(k) = P.row(order[k]);
    Qc.row(k) = Q.row(order[k]);
  }
  CompatibleTriangulationStats local_stats;
  CompatibleTriangulationStats& st = stats ? *stats : local_stats;
  st = {};
  Decomposer decomposer(Pc, Qc, options, st);
  try {
    decomposer.run();
  } catch (const InvalidInput& e) {
    // The inputs were validated above: a sub-polygon that fails is our failure, not the caller's.
    throw SolverError(std::string("compatible triangulation failed: ") + e.what());
  }

  const auto& ps = decomposer.positions(0);
  const auto& qs = decomposer.positions(1);
  const int total = static_cast<int>(ps.size());
  auto out_id = [&](int k) { return k < n ? order[k] : k; };
  CompatibleMesh mesh;
  mesh.num_input_vertices = n;
  mesh.source.resize(total, 2);
  mesh.target.resize(total, 2);
  for (int k = 0; k < total; ++k) {
    mesh.source.row(out_id(k)) = ps[k].transpose();
    mesh.target.row(out_id(k)) = qs[k].transpose();
  }
  // Canonical triangle list: each triangle starts at its smallest index, list sorted.
  std::vector<std::array<int, 3>> tris;
  for (const auto& t : decomposer.triangles()) {
    std::array<int, 3> f{out_id(t[0]), out_id(t[1]), out_id(t[2])};
    std::rotate(f.begin(), std::min_element(f.begin(), f.end()), f.end());
    tris.push_back(f);
  }
  std::sort(tris.begin(), tris.end());
  mesh.triangles.resize(static_cast<Eigen::Index>(tris.size()), 3);
  for (size_t f = 0; f < tris.size(); ++f)
    for (int k = 0; k < 3; ++k) mesh.triangles(f, k) = tris[f][k];
  // The boundary loop in input order (for clockwise input, the reverse of the triangles' loop).
  for (int k = 0; k < n; ++k) mesh.boundary.push_back(k);
  return mesh;
}

}  // namespace morphkit
