// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/geometry/polygon_problem.h"

#include <algorithm>
#include <cmath>
#include <locale>
#include <numeric>
#include <optional>
#include <set>
#include <sstream>
#include <vector>

#include "core/geometry/closed_segments_intersect.h"
#include "core/geometry/orient2d_sign.h"

namespace morphkit {
namespace {

struct Pt {
  double x;
  double y;
};

bool lex_less(const Pt& a, const Pt& b) { return a.x < b.x || (a.x == b.x && a.y < b.y); }
bool same(const Pt& a, const Pt& b) { return a.x == b.x && a.y == b.y; }

// Sign of orient2d(a, b, c): +1 if c is left of a->b (exact, see orient2d_sign()).
int orient(const Pt& a, const Pt& b, const Pt& c) {
  return orient2d_sign(Vec2(a.x, a.y), Vec2(b.x, b.y), Vec2(c.x, c.y));
}

// Closed segments ab and cd intersect; `at` receives one common point (approximate for crossings).
bool segments_intersect(const Pt& a, const Pt& b, const Pt& c, const Pt& d, Pt& at) {
  Vec2 common(0.0, 0.0);
  const bool hit = closed_segments_intersect(Vec2(a.x, a.y), Vec2(b.x, b.y), Vec2(c.x, c.y),
                                             Vec2(d.x, d.y), &common);
  if (hit) at = {common.x(), common.y()};
  return hit;
}

std::string fmt(double v) {
  std::ostringstream s;
  s.imbue(std::locale::classic());
  s.precision(10);
  s << v;
  return s.str();
}

std::string fmt(const Pt& p) { return "(" + fmt(p.x) + ", " + fmt(p.y) + ")"; }

// Shamos-Hoey sweep over the polygon's edges in lexicographic (x, then y) order: any intersection
// is found between two edges that are neighbours in the sweep status at some event.
class EdgeSweep {
public:
  explicit EdgeSweep(const std::vector<Pt>& pts) : p_(pts) {
    const int n = static_cast<int>(p_.size());
    left_.resize(n);
    right_.resize(n);
    for (int e = 0; e < n; ++e) {
      const int a = e;
      const int b = (e + 1) % n;
      const bool forward = lex_less(p_[a], p_[b]);
      left_[e] = forward ? a : b;
      right_[e] = forward ? b : a;
    }
  }

  /// The first intersection found, described, or nullopt for none.
  std::optional<std::string> run() {
    const int n = static_cast<int>(p_.size());
    // Event = (vertex, edge, is_insert). Removals sort before insertions at the same point.
    struct Event {
      int vertex;
      int edge;
      bool insert;
    };
    std::vector<Event> events;
    events.reserve(2 * n);
    for (int e = 0; e < n; ++e) {
      events.push_back({left_[e], e, true});
      events.push_back({right_[e], e, false});
    }
    std::sort(events.begin(), events.end(), [&](const Event& u, const Event& v) {
      const Pt& pu = p_[u.vertex];
      const Pt& pv = p_[v.vertex];
      if (!same(pu, pv)) return lex_less(pu, pv);
      if (u.insert != v.insert) return !u.insert;
      return u.edge < v.edge;
    });

    auto less = [this](int s, int t) { return below(s, t); };
    std::set<int, decltype(less)> status(less);
    std::vector<std::set<int, decltype(less)>::iterator> where(n, status.end());
    for (const Event& ev : events) {
      if (ev.insert) {
        const auto it = status.insert(ev.edge).first;
        where[ev.edge] = it;
        if (it != status.begin()) {
          if (auto problem = check(*std::prev(it), ev.edge)) return problem;
        }
        const auto next = std::next(it);
        if (next != status.end()) {
          if (auto problem = check(ev.edge, *next)) return problem;
        }
      } else {
        const auto it = where[ev.edge];
        const auto next = std::next(it);
        if (it != status.begin() && next != status.end()) {
          if (auto problem = check(*std::prev(it), *next)) return problem;
        }
        status.erase(it);
      }
    }
    return std::nullopt;
  }

private:
  // Is edge s below edge t in the sweep status? Evaluated at the later of the two left endpoints;
  // exact and consistent for edges that do not intersect. Collinear ties fall back to the index.
  bool below(int s, int t) const {
    if (s == t) return false;
    const bool s_first = !lex_less(p_[left_[t]], p_[left_[s]]);
    const int ref = s_first ? s : t;
    const int other = s_first ? t : s;
    const Pt& a = p_[left_[ref]];
    const Pt& b = p_[right_[ref]];
    int o = orient(a, b, p_[left_[other]]);
    if (o == 0) o = orient(a, b, p_[right_[other]]);
    if (o == 0) return s < t;
    // o > 0: `other` is above `ref`.
    return s_first ? o > 0 : o < 0;
  }

  std::optional<std::string> check(int e, int f) const {
    const int n = static_cast<int>(p_.size());
    const int lo = std::min(e, f);
    const int hi = std::max(e, f);
    const Pt& a = p_[lo];
    const Pt& b = p_[(lo + 1) % n];
    const Pt& c = p_[hi];
    const Pt& d = p_[(hi + 1) % n];
    Pt at{0.0, 0.0};
    int shared = -1;
    if ((lo + 1) % n == hi) shared = hi;
    if ((hi + 1) % n == lo) shared = lo;
    if (shared >= 0) {
      // Adjacent edges meet at their shared vertex; anything more means they fold back collinearly.
      const Pt& v = p_[shared];
      const Pt& u = shared == hi ? a : c;
      const Pt& w = shared == hi ? d : b;
      if (orient(u, v, w) != 0) return std::nullopt;
      const bool fold = u.x != v.x ? ((u.x < v.x) == (w.x < v.x)) : ((u.y < v.y) == (w.y < v.y));
      if (!fold) return std::nullopt;
      // Of u and w (on the same ray from v), the one nearer to v lies on both edges.
      at = (std::abs(u.x - v.x) + std::abs(u.y - v.y) <= std::abs(w.x - v.x) + std::abs(w.y - v.y))
               ? u
               : w;
    } else if (!segments_intersect(a, b, c, d, at)) {
      return std::nullopt;
    }
    return "edges " + std::to_string(lo) + "-" + std::to_string((lo + 1) % n) + " and " +
           std::to_string(hi) + "-" + std::to_string((hi + 1) % n) + " intersect at " + fmt(at);
  }

  const std::vector<Pt>& p_;
  std::vector<int> left_;
  std::vector<int> right_;
};

}  // namespace

std::optional<std::string> polygon_problem(const Points2& P) {
  const int n = static_cast<int>(P.rows());
  if (n < 3) return "polygon has " + std::to_string(n) + " vertices (need at least 3)";
  std::vector<Pt> pts(n);
  for (int i = 0; i < n; ++i) {
    if (!std::isfinite(P(i, 0)) || !std::isfinite(P(i, 1))) {
      return "vertex " + std::to_string(i) + " has a non-finite coordinate";
    }
    pts[i] = {P(i, 0), P(i, 1)};
  }

  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int i, int j) {
    if (!same(pts[i], pts[j])) return lex_less(pts[i], pts[j]);
    return i < j;
  });
  for (int k = 0; k + 1 < n; ++k) {
    const int i = order[k];
    const int j = order[k + 1];
    if (same(pts[i], pts[j])) {
      return "vertices " + std::to_string(i) + " and " + std::to_string(j) + " coincide at " +
             fmt(pts[i]);
    }
  }

  bool collinear = true;
  for (int i = 2; i < n && collinear; ++i) collinear = orient(pts[0], pts[1], pts[i]) == 0;
  if (collinear) return std::string("polygon has zero area (all vertices collinear)");

  if (auto crossing = EdgeSweep(pts).run()) return crossing;

  if (signed_area2(P) == 0.0) return std::string("polygon has zero area");
  return std::nullopt;
}

}  // namespace morphkit
