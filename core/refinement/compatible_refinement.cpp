// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/refinement/compatible_refinement.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "core/errors.h"
#include "core/refinement/coarsen_compatible_mesh.h"
#include "core/refinement/compatible_remesh.h"
#include "core/refinement/refinement_mesh.h"
#include "core/refinement/refinement_smoother.h"
#include "core/refinement/subdivide_compatible_mesh.h"
#include "core/triangulation/mesh_quality.h"

namespace morphkit {
namespace {

// A mesh reaches its target when its smallest angle is within this of it (degrees). Where the
// target is a (compatible) corner limit, reaching it exactly would take an exact split of the
// corner, which smoothing only approaches.
constexpr double kReachedSlack = 1e-3;
// Rounds without a new best mesh before the refinement gives up ("no operation improves").
constexpr int kPatience = 80;
// Steps along a longest-edge propagation path before splitting where it stands.
constexpr int kMaxPathSteps = 64;
// Rounds between two global passes (smoothing, flips, remap(), polish()) ...
constexpr int kRemapEvery = 20;
// ... and at least one round per this many vertices between them: a pass costs O(n), so that
// the cost per round stays bounded as the mesh grows (meshes below 1,000 vertices unchanged).
constexpr int kVerticesPerRound = 50;
constexpr int kPathSide = -1;
// polish_angles() aims this far above a mesh's target (degrees), so that it does not stop just
// short of it.
constexpr double kPolishMargin = 0.05;
// A Steiner vertex may be removed again only this many rounds after its insertion (no cycles of
// insertion and removal).
constexpr int kTabu = 30;
// Rounds of polishing, flips and smoothing on the best mesh when it misses its target.
constexpr int kFinalRounds = 10;
// Rounds that cannot pay off: the refinement stops ("no operation improves") once the last
// max(kGainWindow, input vertices) Steiner points have raised the worse mesh's angle-to-target
// ratio by less than kMinGain (0.1 degrees at a 20-degree target). Where the target is out of
// reach, new best meshes that gain hundredths of a degree would otherwise go on for thousands
// of points. A subdivided result that misses the target is kept only at the same rate. Both
// apply once the worse mesh is at kGainFrom of its target: below, every gain counts.
constexpr int kGainWindow = 50;
constexpr double kMinGain = 0.005;
constexpr double kGainFrom = 0.5;

struct Score {
  bool edges_ok = true;
  double worst = 0.0;  // smaller of the two meshes' min angle / target, capped at 1
  double sum = 0.0;
  /// Both meshes at their targets (and no edge too long).
  bool met() const { return edges_ok && worst >= 1.0; }
  bool operator>(const Score& o) const {
    if (edges_ok != o.edges_ok) return edges_ok;
    if (worst != o.worst) return worst > o.worst + 1e-12;
    return sum > o.sum + 1e-12;
  }
};

double edge_length(const RefinementMesh& m, int side, int a, int b) {
  return (m.position(side, a) - m.position(side, b)).norm();
}

// Longest edge (a, b) of triangle t in one mesh, or for side -1 by the product of its lengths in
// both (the length in their geometric-mean metric, the compromise both meshes can share).
std::pair<int, int> longest_edge(const RefinementMesh& m, int side, int t) {
  const auto& tri = m.triangle(t);
  int best = 0;
  double len = -1.0;
  for (int k = 0; k < 3; ++k) {
    const double l = side < 0 ? edge_length(m, 0, tri[k], tri[(k + 1) % 3]) *
                                    edge_length(m, 1, tri[k], tri[(k + 1) % 3])
                              : edge_length(m, side, tri[k], tri[(k + 1) % 3]);
    if (l > len) {
      len = l;
      best = k;
    }
  }
  return {tri[best], tri[(best + 1) % 3]};
}

class Refiner {
public:
  Refiner(const CompatibleMesh& input, const CompatibleRefinementOptions& o, bool remesh)
      : options_(o), mesh_(input), smoother_(mesh_), remesh_(remesh) {
    result_.compatible_corner_limit = mesh_.compatible_corner_limit();
    for (int side = 0; side < 2; ++side) {
      result_.corner_limit[side] = mesh_.corner_limit(side);
      result_.target_angle[side] =
          std::min({o.min_angle_deg, result_.corner_limit[side], result_.compatible_corner_limit});
    }
    for (int side = 0; side < 2; ++side) {
      // Each mesh keeps at least its own input minimum (or its target, if that is lower), which
      // implies the promised floor on the minimum over both.
      floor_[side] = std::min(mesh_.min_angle(side), result_.target_angle[side]);
      smoother_.set_goal(side, result_.target_angle[side]);
    }
    steiner_budget_ = mesh_.num_steiner() + o.max_steiner;
  }

  CompatibleRefinementResult run() {
    RefinementMesh best = mesh_;
    Score best_score = score();
    if (remesh_) {
      CompatibleRemeshOptions ro;
      ro.keep_boundary = options_.keep_boundary;
      ro.max_vertices = mesh_.num_vertices() - mesh_.num_steiner() + steiner_budget_;
      const CompatibleRemeshResult r = remesh_compatible(mesh_, ro);
      result_.splits += r.splits;
      result_.boundary_splits += r.boundary_splits;
      result_.collapses += r.collapses;
      result_.flips += r.flips;
      result_.moves += r.moves;
    }
    result_.flips += mesh_.flip_all();
    result_.moves += smoother_.smooth_all();
    result_.flips += mesh_.flip_all();
    remap();
    polish();
    int since_best = 0, since_global = 0;
    born_.assign(mesh_.num_vertices(), -kTabu);
    const int window = std::max(kGainWindow, mesh_.num_input_vertices());
    int checkpoint_steiner = mesh_.num_steiner();
    double checkpoint_worst = best_score.worst;
    for (;;) {
      const Score s = score();
      if (s > best_score && mesh_.min_angle(0) >= floor_[0] && mesh_.min_angle(1) >= floor_[1]) {
        best = mesh_;
        best_score = s;
        since_best = 0;
      }
      if (options_.progress) options_.progress(std::clamp(best_score.worst, 0.0, 1.0));
      if (s.met()) {
        result_.stop_reason = "target met";
        break;
      }
      if (!s.edges_ok || best_score.worst < kGainFrom) {
        checkpoint_steiner = mesh_.num_steiner();
        checkpoint_worst = best_score.worst;
      } else if (mesh_.num_steiner() - checkpoint_steiner >= window) {
        if (best_score.worst - checkpoint_worst < kMinGain) {
          result_.stop_reason = "no operation improves";
          break;
        }
        checkpoint_steiner = mesh_.num_steiner();
        checkpoint_worst = best_score.worst;
      }
      if (since_best >= kPatience) {
        result_.stop_reason = "no operation improves";
        break;
      }
      if (mesh_.num_steiner() >= steiner_budget_) {
        result_.stop_reason = "Steiner limit";
        break;
      }
      if (result_.iterations >= options_.max_iterations) {
        result_.stop_reason = "iteration limit";
        break;
      }
      ++result_.iterations;
      // Splitting the edges longer than max_edge comes first and always progresses (each split
      // halves one), even while the angles it leaves do not beat the best mesh yet.
      since_best = s.edges_ok ? since_best + 1 : 0;
      if (!s.edges_ok) {
        const auto [a, b] = too_long_edge();
        const int v = split(a, b);
        if (v >= 0) smoother_.improve_around(v, &result_.flips, &result_.moves);
      } else {
        const int v = refine_worst();
        if (v >= 0) smoother_.improve_around(v, &result_.flips, &result_.moves);
      }
      born_.resize(mesh_.num_vertices(), result_.iterations);
      if (++since_global >= std::max(kRemapEvery, mesh_.num_vertices() / kVerticesPerRound)) {
        since_global = 0;
        // Local improvement after each insertion leaves the rest of the mesh where it was: a
        // global pass lets the far vertices follow.
        result_.moves += smoother_.smooth_all(2);
        result_.flips += mesh_.flip_all();
        remap();
        // Polishing costs as much as many rounds: only where the rounds have stopped paying.
        if (since_best >= kRemapEvery) polish();
      }
    }
    // The best mesh, polished in fine steps where it misses its target (alternating with flips
    // and smoothing, at most kFinalRounds times).
    if (!best_score.met()) {
      mesh_ = best;
      for (int round = 0; round < kFinalRounds; ++round) {
        if (polish(true) == 0) {
          // Stuck for these connectivity and positions: flips and one-vertex moves that the
          // polished mesh now allows, then polishing again.
          const int flips = mesh_.flip_all(), moves = smoother_.smooth_all(2);
          result_.flips += flips;
          result_.moves += moves;
          if (flips + moves == 0) break;
        }
        if (!(score() > best_score) || mesh_.min_angle(0) < floor_[0] ||
            mesh_.min_angle(1) < floor_[1])
          continue;  // as in the rounds: each mesh keeps its floor
        best = mesh_;
        best_score = score();
        if (best_score.met()) {
          result_.stop_reason = "target met";
          break;
        }
      }
    }
    result_.target_met = best_score.met();
    result_.remeshed = remesh_;
    result_.mesh = best.mesh();
    score_ = best_score;
    return result_;
  }

  /// The score of the mesh run() returned.
  Score best_score() const { return score_; }

private:
  bool splittable(int a, int b) const {
    if (!options_.keep_boundary) return true;
    const auto t = mesh_.edge_triangles(a, b);
    return t[0] >= 0 && t[1] >= 0;
  }

  // Longest edge over both meshes longer than max_edge, or (-1, -1).
  std::pair<int, int> too_long_edge() const {
    std::pair<int, int> best{-1, -1};
    double len = options_.max_edge;
    if (len <= 0.0) return best;
    for (int t = 0; t < mesh_.num_triangles(); ++t) {
      const auto& tri = mesh_.triangle(t);
      for (int k = 0; k < 3; ++k) {
        const int a = tri[k], b = tri[(k + 1) % 3];
        const double l = std::max(edge_length(mesh_, 0, a, b), edge_length(mesh_, 1, a, b));
        if (l > len && splittable(a, b)) {
          len = l;
          best = {a, b};
        }
      }
    }
    return best;
  }

  Score score() const {
    Score s;
    s.edges_ok = too_long_edge().first < 0;
    s.worst = 1.0;
    for (int side = 0; side < 2; ++side) {
      const double m = mesh_.min_angle(side), target = result_.target_angle[side];
      const double r = m >= target - kReachedSlack ? 1.0 : m / target;
      s.worst = std::min(s.worst, r);
      s.sum += r;
    }
    return s;
  }

  // The mesh further below its target copies the other's shapes when that helps (a global move
  // that local smoothing cannot make), then everything is smoothed and flipped again.
  void remap() {
    const int worse =
        mesh_.min_angle(0) / result_.target_angle[0] < mesh_.min_angle(1) / result_.target_angle[1]
            ? 0
            : 1;
    if (!smoother_.remap_interior(1 - worse)) return;
    ++result_.remaps;
    result_.moves += smoother_.smooth_all(2);
    result_.flips += mesh_.flip_all();
  }

  // Every free vertex of each mesh below its target moved at once (polish_angles()): the joint
  // step that one-vertex smoothing cannot make. The goal is the target; when lifting every angle
  // below it at once fails (least squares would trade the smallest angle for the others), it is
  // a little above the smallest angle; `fine` steps only that little (the end of the run, where
  // the larger goals have failed). @return the meshes it improved.
  int polish(bool fine = false) {
    int kept = 0;
    for (int side = 0; side < 2; ++side) {
      const double target = std::min(result_.target_angle[side] + kPolishMargin, 59.99);
      const double now = mesh_.min_angle(side);
      if (now >= result_.target_angle[side] - kReachedSlack) continue;
      const std::vector<double> goals = fine ? std::vector<double>{now + 0.5, now + 0.1}
                                             : std::vector<double>{target, now + 2.0, now + 0.5};
      for (const double goal : goals) {
        if (goal > target) continue;
        if (smoother_.polish_interior(side, goal)) {
          ++kept;
          break;
        }
      }
    }
    result_.polishes += kept;
    return kept;
  }

  int split(int a, int b) {
    // Midpoints toward a sharp corner could go on halving its edges forever (and far below the
    // precision at which its angle is known): edges that short are left alone.
    for (int side = 0; side < 2; ++side)
      if (edge_length(mesh_, side, a, b) < 2.0 * mesh_.min_spacing(side)) return -1;
    const bool boundary = mesh_.edge_triangles(a, b)[0] < 0 || mesh_.edge_triangles(a, b)[1] < 0;
    const int v = mesh_.split_edge(a, b);
    if (v >= 0) {
      ++result_.splits;
      result_.boundary_splits += boundary;
    }
    return v;
  }

  // One step for the triangle farthest below its mesh's target: a flip of one of its edges that
  // pays off after smoothing, else Rivara's longest-edge propagation path (lengths in the
  // geometric-mean metric of both meshes) and the midpoint of its terminal edge, in both meshes.
  int refine_worst() {
    int worst_t = -1;
    double worst = 2.0;
    for (int t = 0; t < mesh_.num_triangles(); ++t) {
      for (int side = 0; side < 2; ++side) {
        const double r = mesh_.triangle_min_angle(side, t) / result_.target_angle[side];
        if (r < worst) {
          worst = r;
          worst_t = t;
        }
      }
    }
    if (worst_t < 0) return -1;
    // A flip that pays off once its vertices are smoothed costs no Steiner point: try it first.
    const auto tri = mesh_.triangle(worst_t);
    for (int k = 0; k < 3; ++k) {
      if (smoother_.try_flip_and_smooth(tri[k], tri[(k + 1) % 3])) {
        ++result_.flips;
        return tri[k];
      }
    }
    // So does removing a Steiner vertex of it that crowds its neighbours (a cap's apex, a point
    // squeezed against an edge).
    for (int k = 0; k < 3; ++k) {
      for (const auto& [v, u] :
           {std::pair{tri[k], tri[(k + 1) % 3]}, std::pair{tri[(k + 1) % 3], tri[k]}}) {
        if (v >= static_cast<int>(born_.size()) || result_.iterations - born_[v] < kTabu) continue;
        const int last = mesh_.num_vertices() - 1;
        const int w = mesh_.try_collapse(v, u);
        if (w >= 0) {
          ++result_.collapses;
          born_[v] = born_[last];  // the last vertex took index v
          born_.pop_back();
          return w;
        }
      }
    }
    int t = worst_t;
    for (int step = 0; step < kMaxPathSteps; ++step) {
      const auto [a, b] = longest_edge(mesh_, kPathSide, t);
      const int across = mesh_.edge_triangles(b, a)[0];
      if (across < 0) {
        if (splittable(a, b)) return split(a, b);
        break;
      }
      const auto [c, d] = longest_edge(mesh_, kPathSide, across);
      if ((c == b && d == a) || (c == a && d == b)) return split(a, b);
      t = across;
    }
    const int v = mesh_.insert_in_triangle(t, {1.0 / 3.0, 1.0 / 3.0, 1.0 / 3.0});
    result_.insertions += v >= 0;
    return v;
  }

  CompatibleRefinementOptions options_;
  RefinementMesh mesh_;
  RefinementSmoother smoother_;  // on mesh_
  bool remesh_ = false;
  Score score_;
  CompatibleRefinementResult result_;
  double floor_[2] = {0.0, 0.0};
  std::vector<int> born_;  // per vertex, the round that inserted it (0: before the rounds)
  int steiner_budget_ = 0;
};

// Progress of a later run, never below what an earlier one reached.
CompatibleRefinementOptions continued(const CompatibleRefinementOptions& options, double reached) {
  CompatibleRefinementOptions o = options;
  if (options.progress) {
    const double floor = std::clamp(reached, 0.0, 1.0);
    o.progress = [progress = options.progress, floor](double p) { progress(std::max(p, floor)); };
  }
  return o;
}

struct Attempt {
  CompatibleRefinementResult result;
  Score score;
};

// The local run, and if it misses the target (and options.remesh) the run from the remeshed
// input: the better of the two (on a tie, the one with fewer vertices).
Attempt refine_twice(const CompatibleMesh& mesh, const CompatibleRefinementOptions& options) {
  Refiner local(mesh, options, false);
  Attempt best{local.run(), local.best_score()};
  if (best.result.target_met || !options.remesh) return best;
  Refiner remeshing(mesh, continued(options, best.score.worst), true);
  Attempt other{remeshing.run(), remeshing.best_score()};
  const bool tie = !(other.score > best.score) && !(best.score > other.score);
  if (other.score > best.score ||
      (tie && other.result.mesh.source.rows() < best.result.mesh.source.rows()))
    return other;
  return best;
}

}  // namespace

CompatibleRefinementResult refine_compatible_mesh(const CompatibleMesh& mesh,
                                                  const CompatibleRefinementOptions& options) {
  if (!(options.min_angle_deg > 0.0 && options.min_angle_deg < 60.0))
    throw InvalidInput("min_angle_deg must be in (0, 60)");
  if (options.max_steiner < 0) throw InvalidInput("max_steiner must not be negative");
  if (!(options.max_edge >= 0.0)) throw InvalidInput("max_edge must not be negative");
  if (options.max_iterations < 0) throw InvalidInput("max_iterations must not be negative");
  if (options.subdivisions < 0) throw InvalidInput("subdivisions must not be negative");
  Attempt best = refine_twice(mesh, options);
  // Where the target is missed, the operations have settled for this connectivity: the best
  // mesh subdivided keeps its angles and gives them four times the triangles to work with.
  // Each floor is the input's, as in every run (the subdivided mesh's own may lie a rounding
  // error below it).
  const long n = mesh.source.rows() - mesh.num_input_vertices;
  const long budget = n + options.max_steiner;
  const MeshQuality input = mesh_quality(mesh);
  for (int level = 1;
       level <= options.subdivisions && !best.result.target_met && !options.keep_boundary;
       ++level) {
    const CompatibleMesh fine = subdivide_compatible_mesh(best.result.mesh);
    const long steiner = fine.source.rows() - fine.num_input_vertices;
    if (steiner > budget) break;
    CompatibleRefinementOptions o = continued(options, best.score.worst);
    o.max_steiner = static_cast<int>(budget - steiner);
    Attempt next = refine_twice(fine, o);
    const MeshQuality q = mesh_quality(next.result.mesh);
    const bool floors =
        q.source.min_angle >= std::min(input.source.min_angle, best.result.target_angle[0]) &&
        q.target.min_angle >= std::min(input.target.min_angle, best.result.target_angle[1]);
    if (!(next.score > best.score) || !floors) break;
    // Short of the target, the four times as many points must pay off at the rate the rounds
    // must (kMinGain per window of Steiner points).
    const long added = next.result.mesh.source.rows() - best.result.mesh.source.rows();
    const double window = std::max(kGainWindow, mesh.num_input_vertices);
    if (!next.result.target_met && best.score.worst >= kGainFrom &&
        next.score.worst - best.score.worst < kMinGain * added / window)
      break;
    next.result.subdivisions = level;
    best = std::move(next);
  }
  if (options.coarsen) {
    RefinementMesh coarse(best.result.mesh);
    std::array<double, 2> floor{};
    for (int side = 0; side < 2; ++side)
      floor[side] = std::min(best.result.target_angle[side], coarse.min_angle(side));
    const CoarseningResult c = coarsen_compatible_mesh(coarse, floor, options.max_edge);
    // A flip weighs both meshes' angles together, so each floor is checked again on the whole.
    if (c.collapses > 0 && coarse.min_angle(0) >= floor[0] && coarse.min_angle(1) >= floor[1]) {
      best.result.mesh = coarse.mesh();
      best.result.coarsened = c.collapses;
      best.result.flips += c.flips;
      best.result.moves += c.moves;
    }
  }
  return best.result;
}

}  // namespace morphkit
