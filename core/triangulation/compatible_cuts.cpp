// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/triangulation/compatible_cuts.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <tuple>
#include <utility>

#include "core/errors.h"
#include "core/triangulation/domain_paths.h"
#include "core/triangulation/loop_domain.h"

namespace morphkit {
namespace {

// Candidate pairs tested for a straight cut, and pairs tried for link paths, per cut.
constexpr std::size_t kMaxStraightTries = 20000;
constexpr int kMaxLinkTries = 400;

// Every vertex of a shape in compatible_cuts()'s numbering.
Points2 stacked(const PolygonWithHoles& S) {
  Eigen::Index n = S.outer.rows();
  for (const Points2& h : S.holes) n += h.rows();
  Points2 V(n, 2);
  V.topRows(S.outer.rows()) = S.outer;
  Eigen::Index at = S.outer.rows();
  for (const Points2& h : S.holes) {
    V.middleRows(at, h.rows()) = h;
    at += h.rows();
  }
  return V;
}

// Adds bends on the longest segments of the polyline a, bends..., b until it has m bends.
Points2 with_bends(const Vec2& a, const Points2& bends, const Vec2& b, int m) {
  std::vector<Vec2> p{a};
  for (Eigen::Index k = 0; k < bends.rows(); ++k) p.emplace_back(bends(k, 0), bends(k, 1));
  p.push_back(b);
  while (static_cast<int>(p.size()) - 2 < m) {
    std::size_t longest = 0;
    for (std::size_t k = 1; k + 1 < p.size(); ++k) {
      if ((p[k + 1] - p[k]).squaredNorm() > (p[longest + 1] - p[longest]).squaredNorm())
        longest = k;
    }
    p.insert(p.begin() + static_cast<long>(longest) + 1, 0.5 * (p[longest] + p[longest + 1]));
  }
  Points2 out(static_cast<Eigen::Index>(p.size() - 2), 2);
  for (std::size_t k = 1; k + 1 < p.size(); ++k) {
    out.row(static_cast<Eigen::Index>(k - 1)) = p[k].transpose();
  }
  return out;
}

class CutBuilder {
public:
  CutBuilder(const PolygonWithHoles& P, const PolygonWithHoles& Q)
      : VP_(stacked(P)), VQ_(stacked(Q)), P_(VP_, {}), Q_(VQ_, {}) {
    const std::size_t num_loops = 1 + P.holes.size();
    std::vector<std::vector<int>> loops(num_loops);
    int at = 0;
    for (std::size_t l = 0; l < num_loops; ++l) {
      const Points2& L = l == 0 ? P.outer : P.holes[l - 1];
      const int n = static_cast<int>(L.rows());
      // Domain on the left: the outer loop counter-clockwise, holes clockwise.
      const bool forward = (signed_area2(L) > 0) == (l == 0);
      for (int k = 0; k < n; ++k) {
        loops[l].push_back(at + (forward ? k : n - 1 - k));
        loop_of_.push_back(static_cast<int>(l));
        position_.push_back(k);
      }
      sizes_.push_back(n);
      at += n;
    }
    P_ = LoopDomain(VP_, loops);
    Q_ = LoopDomain(VQ_, loops);
    scale_p_ = std::sqrt(std::abs(signed_area2(P.outer)));
    scale_q_ = std::sqrt(std::abs(signed_area2(Q.outer)));
    used_.assign(loop_of_.size(), 0);
    free_ = sizes_;
    pending_.assign(num_loops, 2);
    pending_[0] = 0;
  }

  std::vector<CompatibleCut> run(CompatibleCutStats* stats) {
    const int num_loops = static_cast<int>(sizes_.size());
    std::vector<int> parent(static_cast<std::size_t>(num_loops), -1), first_a(parent), order;
    std::vector<char> joined(static_cast<std::size_t>(num_loops), 0);
    joined[0] = 1;
    for (int step = 1; step < num_loops; ++step) {
      int best = -1;
      double best_cost = 0.0;
      for (int h = 1; h < num_loops; ++h) {
        if (joined[h]) continue;
        const auto c = candidates(
            h, [&](int l) { return joined[l] != 0; }, -1);
        if (!c.empty() && (best < 0 || std::get<0>(c[0]) < best_cost)) {
          best = h;
          best_cost = std::get<0>(c[0]);
        }
      }
      if (best < 0) throw SolverError("compatible_cuts: no free vertex to join a hole to");
      const CompatibleCut& cut = make_cut(
          best, [&](int l) { return joined[l] != 0; }, -1);
      parent[best] = loop_of_[cut.b];
      first_a[best] = cut.a;
      joined[best] = 1;
      order.push_back(best);
    }
    for (const int h : order) {
      std::vector<char> below(static_cast<std::size_t>(num_loops), 0);  // h's subtree
      for (int l = 0; l < num_loops; ++l) {
        for (int u = l; u >= 0 && !below[l]; u = parent[u]) below[l] = u == h;
      }
      make_cut(
          h, [&](int l) { return below[l] == 0; }, first_a[h]);
    }
    if (stats) *stats = stats_;
    return cuts_;
  }

private:
  using Candidate = std::tuple<double, int, int>;  // cost, a, b

  Vec2 p(int v) const { return P_.point(v); }
  Vec2 q(int v) const { return Q_.point(v); }

  // Unused pairs (a on hole h, b on a loop `allowed` accepts), cheapest first. With away >= 0,
  // only hole vertices at least a third of the hole away from vertex `away`.
  template <class Allowed>
  std::vector<Candidate> candidates(int h, const Allowed& allowed, int away) const {
    std::vector<Candidate> out;
    const int n = static_cast<int>(loop_of_.size());
    const int size = sizes_[h];
    const int gap = std::max(1, size / 3);
    for (int a = 0; a < n; ++a) {
      if (loop_of_[a] != h || used_[a]) continue;
      if (away >= 0) {
        const int d = std::abs(position_[a] - position_[away]);
        if (std::min(d, size - d) < gap) continue;
      }
      for (int b = 0; b < n; ++b) {
        const int l = loop_of_[b];
        // A hole keeps a free vertex for each cut of its own still to come.
        if (used_[b] || l == h || !allowed(l) || free_[l] <= pending_[l]) continue;
        out.emplace_back((p(a) - p(b)).norm() / scale_p_ + (q(a) - q(b)).norm() / scale_q_, a, b);
      }
    }
    std::sort(out.begin(), out.end());
    return out;
  }

  // The cheapest valid cut from hole h; first with hole vertices away from `away`, then any.
  template <class Allowed>
  const CompatibleCut& make_cut(int h, const Allowed& allowed, int away) {
    if (away >= 0) {
      if (const CompatibleCut* cut = try_cut(candidates(h, allowed, away))) return *cut;
    }
    if (const CompatibleCut* cut = try_cut(candidates(h, allowed, -1))) return *cut;
    throw SolverError("compatible_cuts: no cut valid in both shapes found for hole " +
                      std::to_string(h - 1));
  }

  const CompatibleCut* try_cut(const std::vector<Candidate>& c) {
    std::vector<std::pair<int, int>> one_sided;  // (index into c, 0 = straight in P, 1 = in Q)
    for (std::size_t i = 0; i < c.size() && i < kMaxStraightTries; ++i) {
      const auto [cost, a, b] = c[i];
      const bool in_p = P_.clear(p(a), a, p(b), b);
      const bool in_q = Q_.clear(q(a), a, q(b), b);
      if (in_p && in_q) return &add(a, b, Points2(0, 2), Points2(0, 2));
      if ((in_p || in_q) && static_cast<int>(one_sided.size()) < kMaxLinkTries) {
        one_sided.emplace_back(static_cast<int>(i), in_p ? 0 : 1);
      }
    }
    // The domains do not change until the cut is added: one triangulation each serves every try.
    std::optional<DomainPaths> paths_p, paths_q;
    const auto in_p = [&](int a, int b) {
      if (!paths_p) paths_p.emplace(P_);
      return paths_p->path(a, b);
    };
    const auto in_q = [&](int a, int b) {
      if (!paths_q) paths_q.emplace(Q_);
      return paths_q->path(a, b);
    };
    for (const auto& [i, straight_side] : one_sided) {
      const int a = std::get<1>(c[static_cast<std::size_t>(i)]);
      const int b = std::get<2>(c[static_cast<std::size_t>(i)]);
      const std::optional<Points2> bends = straight_side == 0 ? in_q(a, b) : in_p(a, b);
      if (!bends) continue;
      return straight_side == 0 ? &add(a, b, Points2(0, 2), *bends)
                                : &add(a, b, *bends, Points2(0, 2));
    }
    for (std::size_t i = 0; i < c.size() && static_cast<int>(i) < kMaxLinkTries; ++i) {
      const int a = std::get<1>(c[i]), b = std::get<2>(c[i]);
      const std::optional<Points2> bp = in_p(a, b);
      if (!bp) continue;
      const std::optional<Points2> bq = in_q(a, b);
      if (bq) return &add(a, b, *bp, *bq);
    }
    return nullptr;
  }

  const CompatibleCut& add(int a, int b, const Points2& bp, const Points2& bq) {
    const int m = static_cast<int>(std::max(bp.rows(), bq.rows()));
    CompatibleCut cut{a, b, with_bends(p(a), bp, p(b), m), with_bends(q(a), bq, q(b), m)};
    P_.add_wall_path(a, cut.source_path, b);
    Q_.add_wall_path(a, cut.target_path, b);
    used_[a] = used_[b] = 1;
    --free_[loop_of_[a]];
    --free_[loop_of_[b]];
    --pending_[loop_of_[a]];
    ++(m == 0 ? stats_.straight_cuts : stats_.link_cuts);
    stats_.cut_steiner += m;
    cuts_.push_back(std::move(cut));
    return cuts_.back();
  }

  Points2 VP_, VQ_;
  LoopDomain P_, Q_;
  std::vector<int> loop_of_, position_, sizes_;
  std::vector<int> free_, pending_;  ///< per loop: unused vertices, own cuts still to make
  std::vector<char> used_;
  double scale_p_ = 1.0, scale_q_ = 1.0;
  std::vector<CompatibleCut> cuts_;
  CompatibleCutStats stats_;
};

}  // namespace

std::vector<CompatibleCut> compatible_cuts(const PolygonWithHoles& P, const PolygonWithHoles& Q,
                                           CompatibleCutStats* stats) {
  return CutBuilder(P, Q).run(stats);
}

}  // namespace morphkit
