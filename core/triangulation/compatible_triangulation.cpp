// SPDX-License-Identifier: GPL-3.0-or-later
// Compatible triangulation by compatible decomposition (thesis ch. 3, Algorithm 3.1).
#include "core/triangulation/compatible_triangulation.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <exception>
#include <optional>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <vector>

#include "core/errors.h"
#include "core/geometry/pi.h"
#include "core/geometry/validate_polygon.h"
#include "core/triangulation/common_diagonal_splits.h"
#include "core/triangulation/convex_pair_triangulation.h"
#include "core/triangulation/link_path_splits.h"
#include "core/triangulation/optimal_pair_triangulation.h"
#include "core/triangulation/overlay_pair_triangulation.h"
#include "core/triangulation/sub_polygon_pair.h"

namespace morphkit {
namespace {

// Alternatives tried per sub-polygon pair when a subtree fails, and the total retry budget.
constexpr size_t kAlternatives = 4;
constexpr int kMaxRetries = 2000;

// A split failed: a sub-polygon pair it made (or one made below it) could not be triangulated, or
// the Steiner budget ran out on the way. The node that made the split rolls everything back and
// tries its next split. Thrown only by Decomposer::apply_split(), from the data errors of the
// units below (InvalidInput, SolverError); anything else is a bug and is not retried.
class SplitFailed : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

using VisibilityLists = std::unordered_map<int, std::vector<int>>;  // global id -> visible ids

// A pair of corresponding sub-polygons (same global vertex ids, counter-clockwise in both).
struct Node {
  std::vector<int> ids;
  // Per polygon (0 source, 1 target): for each vertex that may be reflex, the vertices it sees.
  // Inherited by the children of a diagonal split (a straight segment cannot cross the diagonal
  // twice); recomputed after a link-path split.
  std::optional<VisibilityLists> vis[2];
  // The node's share [share_begin, share_end) of the progress fraction (see share_progress()).
  double share_begin = 0.0, share_end = 1.0;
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
    std::vector<PairSplit> splits;
  };

  // Depth first. When a subtree fails (a degenerate leaf, a sub-polygon that cannot be split),
  // everything it added is rolled back and the node's next-best split is tried.
  void solve(Node& node) {
    Plan plan;
    plan.poly[0] = local(node, 0);
    plan.poly[1] = local(node, 1);
    if (plan_node(node, plan)) {
      finish_leaf(node);
      return;
    }
    std::exception_ptr failure;
    for (size_t i = 0; i < plan.splits.size() && i < kAlternatives; ++i) {
      const size_t vertices = pos_[0].size(), triangles = tris_.size();
      const CompatibleTriangulationStats stats = stats_;
      try {
        apply_split(node, plan.splits[i]);
        return;
      } catch (const SplitFailed&) {
        failure = std::current_exception();
        pos_[0].resize(vertices);
        pos_[1].resize(vertices);
        tris_.resize(triangles);
        stats_ = stats;
        stats_.abandoned_splits = ++abandoned_;
        if (++retries_ > kMaxRetries) throw;
      }
    }
    // Nothing splits this pair (or every split failed below): the overlay works unless rounding
    // spoils it, and then the error is that of the last failed split, if any.
    try {
      emit_pair(node.ids, overlay_pair_triangulation(plan.poly[0], plan.poly[1]), 0);
    } catch (const SolverError&) {
      if (failure) std::rethrow_exception(failure);
      throw;
    }
    ++stats_.leaves;
    ++stats_.overlay_leaves;
    finish_leaf(node);
  }

  // Splits the node and solves its children. A data error on the way means that this split
  // failed; it leaves as SplitFailed, with the message the caller would see.
  void apply_split(Node& node, const PairSplit& split) {
    try {
      std::vector<Node> children;
      if (split.path_polygon < 0) {
        ++stats_.common_diagonal_splits;
        children = split_by_diagonal(node, split.a, split.b);
      } else {
        ++stats_.link_path_splits;
        children = split_by_link_path(node, split);
      }
      share_progress(node, children);
      for (Node& child : children) solve(child);
    } catch (const InvalidInput& e) {
      // The inputs were validated: a sub-polygon that fails is our failure, not the caller's.
      throw SplitFailed(std::string("compatible triangulation failed: ") + e.what());
    } catch (const SolverError& e) {
      throw SplitFailed(e.what());
    }
  }

  // Emits the node as a leaf and returns true, or fills plan.splits (best first) and returns false.
  bool plan_node(Node& node, Plan& plan) {
    const int n = static_cast<int>(node.ids.size());
    SubPolygonPair pair(plan.poly[0], plan.poly[1], node.ids);
    std::unordered_map<int, int> local_of;
    for (int i = 0; i < n; ++i) local_of[node.ids[i]] = i;

    // Sight lines: of every vertex when the Steiner-free table is built, else of the candidates;
    // inherited through diagonal splits, so most nodes walk their triangulation for few vertices.
    const bool tabulate = n <= options_.optimal_max_vertices && n > 3;
    for (int s = 0; s < 2; ++s) {
      if (!node.vis[s]) node.vis[s].emplace();
      auto need = [&](int i) {
        const auto known = node.vis[s]->find(node.ids[i]);
        if (known != node.vis[s]->end()) {
          std::vector<int> seen;
          for (int g : known->second) seen.push_back(local_of.at(g));
          std::sort(seen.begin(), seen.end());
          pair.set_sight_lines(s, i, std::move(seen));
          return;
        }
        std::vector<int> seen;
        for (int j : pair.sight_lines(s, i)) seen.push_back(node.ids[j]);
        std::sort(seen.begin(), seen.end());
        (*node.vis[s])[node.ids[i]] = std::move(seen);
      };
      if (tabulate)
        for (int i = 0; i < n; ++i) need(i);
      else
        for (int i : pair.candidates()) need(i);
    }

    std::optional<SteinerFreeTable> table;  // Steiner-free solutions of the node's sub-polygons
    if (tabulate) {
      std::vector<std::vector<int>> seen[2];
      for (int s = 0; s < 2; ++s)
        for (int i = 0; i < n; ++i) seen[s].push_back(pair.sight_lines(s, i));
      table.emplace(pair.polygon(0), pair.polygon(1), seen[0], seen[1]);
      if (table->solvable(0, n - 1)) {
        ++stats_.leaves;
        ++stats_.optimal_leaves;
        emit_triangles(node.ids, table->triangles(0, n - 1));
        return true;
      }
    }
    const bool convex0 = pair.reflex_count(0) == 0, convex1 = pair.reflex_count(1) == 0;
    if (convex0 || convex1) {
      try {
        emit_leaf(node, plan.poly, convex0, convex1);
        return true;
      } catch (const SolverError&) {
        return false;  // no splits planned: solve() falls back to the overlay
      }
    }
    plan.splits = common_diagonal_splits(pair, table ? &*table : nullptr);
    if (plan.splits.empty())
      plan.splits = link_path_splits(pair, n <= options_.optimal_max_vertices);
    return false;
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

  std::vector<Node> split_by_link_path(const Node& node, const PairSplit& split) {
    std::vector<int> steiner;
    for (size_t k = 0; k < split.steiner[0].size(); ++k) {
      steiner.push_back(static_cast<int>(pos_[0].size()));
      pos_[0].push_back(split.steiner[0][k]);
      pos_[1].push_back(split.steiner[1][k]);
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

  // Divides the node's share of the progress among its children in proportion to their vertex
  // count minus 2 (their triangles without Steiner points). The last child ends where the node
  // ends, so the last leaf of the whole decomposition ends at exactly 1.
  static void share_progress(const Node& node, std::vector<Node>& children) {
    int total = 0;
    for (const Node& child : children) total += static_cast<int>(child.ids.size()) - 2;
    const double width = node.share_end - node.share_begin;
    int before = 0;
    double begin = node.share_begin;
    for (size_t k = 0; k < children.size(); ++k) {
      before += static_cast<int>(children[k].ids.size()) - 2;
      children[k].share_begin = begin;
      children[k].share_end =
          k + 1 == children.size() ? node.share_end : node.share_begin + width * before / total;
      begin = children[k].share_end;
    }
  }

  // Reports the end of a finished leaf's share, unless a larger fraction was already reported
  // (before a split above it was abandoned), so that the reported fraction never decreases.
  void finish_leaf(const Node& node) {
    if (!options_.progress || !(node.share_end > reported_)) return;
    reported_ = node.share_end;
    options_.progress(reported_);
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
  }

  static double smallest_angle(const PairTriangulation& t, const std::vector<Vec2>& poly,
                               const std::vector<Vec2>& steiner) {
    const int n = static_cast<int>(poly.size());
    auto at = [&](int i) -> const Vec2& { return i < n ? poly[i] : steiner[i - n]; };
    double m = kPi;
    for (const auto& f : t.triangles)
      for (int k = 0; k < 3; ++k)
        m = std::min(m,
                     angle_between(at(f[(k + 1) % 3]) - at(f[k]), at(f[(k + 2) % 3]) - at(f[k])));
    return m;
  }

  void check_budget() const {
    if (static_cast<int>(pos_[0].size()) - input_count_ > options_.max_steiner)
      throw SolverError("compatible triangulation: more than " +
                        std::to_string(options_.max_steiner) +
                        " Steiner points needed (raise max_steiner)");
  }

  const CompatibleTriangulationOptions& options_;
  CompatibleTriangulationStats& stats_;
  std::vector<Vec2> pos_[2];
  std::vector<std::array<int, 3>> tris_;
  int input_count_ = 0;
  int retries_ = 0;
  int abandoned_ = 0;
  double reported_ = 0.0;  // the largest progress fraction reported so far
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
  } catch (const SplitFailed& e) {
    throw SolverError(e.what());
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
