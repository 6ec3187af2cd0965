// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/triangulation/segment_overlay.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <utility>

#include "core/geometry/orient2d_sign.h"

namespace morphkit {
namespace {

struct Split {
  double t;  // parameter along the segment, 0 at its first end
  int vertex;
  bool operator<(const Split& o) const { return t < o.t || (t == o.t && vertex < o.vertex); }
};

// Parameter of a point on the segment's line (a projection; exact points lie on the segment).
double parameter(const Vec2& a, const Vec2& b, const Vec2& p) {
  return (p - a).dot(b - a) / (b - a).squaredNorm();
}

// Does p lie on segment ab, strictly between its ends? Exactly when `orient` (the exact sign of
// orient(a, b, p)) is 0; otherwise when p is within eps of the segment and more than eps from
// both ends.
bool on_segment(const Vec2& a, const Vec2& b, const Vec2& p, int orient, double eps) {
  if (p == a || p == b) return false;
  const double len = (b - a).norm();
  const double t = parameter(a, b, p);
  if (orient == 0) return t > 0.0 && t < 1.0;
  return std::abs(orient2(a, b, p)) <= eps * len && t > eps / len && t < 1.0 - eps / len;
}

}  // namespace

SegmentOverlay segment_overlay(const std::vector<Vec2>& points,
                               const std::vector<std::array<int, 2>>& segments) {
  SegmentOverlay out;
  out.points = points;
  std::vector<Vec2>& P = out.points;
  Vec2 lo = Vec2::Zero(), hi = Vec2::Zero();
  if (!points.empty()) lo = hi = points[0];
  for (const Vec2& p : points) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const double eps = kOnSegmentTolerance * (hi - lo).norm();
  const std::size_t ns = segments.size();
  std::vector<std::vector<Split>> splits(ns);
  for (std::size_t s = 0; s < ns; ++s) {
    splits[s] = {{0.0, segments[s][0]}, {1.0, segments[s][1]}};
  }

  // Segments by smallest x, so that each is compared only with those whose x ranges overlap.
  std::vector<std::size_t> order(ns);
  for (std::size_t s = 0; s < ns; ++s) order[s] = s;
  const auto xmin = [&](std::size_t s) {
    return std::min(points[segments[s][0]].x(), points[segments[s][1]].x());
  };
  const auto xmax = [&](std::size_t s) {
    return std::max(points[segments[s][0]].x(), points[segments[s][1]].x()) + eps;
  };
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return xmin(a) < xmin(b) || (xmin(a) == xmin(b) && a < b);
  });
  // Points on a grid of cell eps: a crossing within eps of a point already there (an input point
  // or an earlier crossing: three segments crossing at one point, up to rounding) is that point.
  std::map<std::pair<long long, long long>, std::vector<int>> grid;
  const auto cell = [&](const Vec2& p) {
    return std::make_pair(static_cast<long long>(std::floor((p.x() - lo.x()) / eps)),
                          static_cast<long long>(std::floor((p.y() - lo.y()) / eps)));
  };
  for (std::size_t v = 0; v < P.size() && eps > 0.0; ++v)
    grid[cell(P[v])].push_back(static_cast<int>(v));
  const auto point_at = [&](const Vec2& p) {
    if (eps > 0.0) {
      const auto [cx, cy] = cell(p);
      for (long long gx = cx - 1; gx <= cx + 1; ++gx) {
        for (long long gy = cy - 1; gy <= cy + 1; ++gy) {
          const auto it = grid.find({gx, gy});
          if (it == grid.end()) continue;
          for (const int v : it->second) {
            if ((P[static_cast<std::size_t>(v)] - p).norm() <= eps) return v;
          }
        }
      }
    }
    const int x = static_cast<int>(P.size());
    P.push_back(p);
    if (eps > 0.0) grid[cell(p)].push_back(x);
    ++out.crossings;
    return x;
  };

  // Calls visit(s, u) for every pair of segments whose bounding boxes (grown by eps) overlap.
  const auto close_pairs = [&](const auto& visit) {
    for (std::size_t i = 0; i < ns; ++i) {
      const std::size_t s = order[i];
      const Vec2 A = points[segments[s][0]], B = points[segments[s][1]];
      const double ylo = std::min(A.y(), B.y()) - eps, yhi = std::max(A.y(), B.y()) + eps;
      for (std::size_t j = i + 1; j < ns && xmin(order[j]) <= xmax(s); ++j) {
        const std::size_t u = order[j];
        const Vec2 C = points[segments[u][0]], D = points[segments[u][1]];
        if (std::max(C.y(), D.y()) < ylo || std::min(C.y(), D.y()) > yhi) continue;
        visit(s, u);
      }
    }
  };
  // Is end v of another segment on segment s (or one of its ends)?
  const auto end_on = [&](std::size_t s, int v) {
    const int a = segments[s][0], b = segments[s][1];
    if (v == a || v == b) return true;
    const Vec2 &A = points[a], &B = points[b];
    return on_segment(A, B, points[v], orient2d_sign(A, B, points[v]), eps);
  };

  // A segment lying along another (both ends on it: a chord and the pieces of the same chord in
  // another triangulation, split by a Steiner point computed on it) is covered: its ends split
  // the covering segment, which alone takes part in the crossings, so that a segment crossing
  // both makes one crossing point, not two a rounding error apart.
  std::vector<long> cover(ns, -1);
  close_pairs([&](std::size_t s, std::size_t u) {
    if (end_on(s, segments[u][0]) && end_on(s, segments[u][1])) cover[u] = static_cast<long>(s);
    if (end_on(u, segments[s][0]) && end_on(u, segments[s][1])) cover[s] = static_cast<long>(u);
  });
  for (std::size_t u = 0; u < ns; ++u) {
    if (cover[u] < 0) continue;
    std::size_t root = static_cast<std::size_t>(cover[u]);
    for (std::size_t guard = 0; cover[root] >= 0 && guard < ns; ++guard) {
      root = static_cast<std::size_t>(cover[root]);
    }
    const Vec2 &A = points[segments[root][0]], &B = points[segments[root][1]];
    for (const int v : segments[u]) {
      if (v != segments[root][0] && v != segments[root][1]) {
        splits[root].push_back({parameter(A, B, points[v]), v});
      }
    }
  }

  close_pairs([&](std::size_t s, std::size_t u) {
    if (cover[s] >= 0 || cover[u] >= 0) return;
    const int a = segments[s][0], b = segments[s][1];
    const int c = segments[u][0], d = segments[u][1];
    const Vec2 A = points[a], B = points[b], C = points[c], D = points[d];
    const int o_c = orient2d_sign(A, B, C), o_d = orient2d_sign(A, B, D);
    const int o_a = orient2d_sign(C, D, A), o_b = orient2d_sign(C, D, B);
    bool touch = false;  // an end of one lies on the other (shared ends excluded)
    const auto on = [&](std::size_t seg, const Vec2& p0, const Vec2& p1, int orient, int v) {
      if (!on_segment(p0, p1, points[v], orient, eps)) return;
      splits[seg].push_back({parameter(p0, p1, points[v]), v});
      touch = true;
    };
    on(s, A, B, o_c, c);
    on(s, A, B, o_d, d);
    on(u, C, D, o_a, a);
    on(u, C, D, o_b, b);
    if (touch || a == c || a == d || b == c || b == d) return;
    if (o_c * o_d < 0 && o_a * o_b < 0) {
      const double oa = orient2(C, D, A), ob = orient2(C, D, B);
      const double t = oa / (oa - ob);  // in (0, 1): the signs differ
      const int x = point_at(A + t * (B - A));
      splits[s].push_back({parameter(A, B, P[static_cast<std::size_t>(x)]), x});
      splits[u].push_back({parameter(C, D, P[static_cast<std::size_t>(x)]), x});
    }
  });

  // The pieces of every segment, merged into one edge set.
  std::set<std::pair<int, int>> edges;
  for (std::size_t s = 0; s < ns; ++s) {
    if (cover[s] >= 0) continue;  // its pieces are those of the covering segment
    std::vector<Split>& list = splits[s];
    std::sort(list.begin(), list.end());
    for (std::size_t k = 0; k + 1 < list.size(); ++k) {
      const int v = list[k].vertex, w = list[k + 1].vertex;
      if (v != w) edges.insert({std::min(v, w), std::max(v, w)});
    }
  }

  // Neighbours of each vertex in counter-clockwise angular order.
  const std::size_t nv = P.size();
  std::vector<std::vector<std::pair<double, int>>> around(nv);
  for (const auto& [v, w] : edges) {
    const Vec2 e = P[static_cast<std::size_t>(w)] - P[static_cast<std::size_t>(v)];
    around[static_cast<std::size_t>(v)].push_back({std::atan2(e.y(), e.x()), w});
    around[static_cast<std::size_t>(w)].push_back({std::atan2(-e.y(), -e.x()), v});
  }
  std::vector<std::vector<int>> nbr(nv);
  for (std::size_t v = 0; v < nv; ++v) {
    std::sort(around[v].begin(), around[v].end());
    for (const auto& [angle, w] : around[v]) nbr[v].push_back(w);
  }
  const auto position = [&](int v, int w) {  // index of w in v's neighbours
    const std::vector<int>& n = nbr[static_cast<std::size_t>(v)];
    return static_cast<std::size_t>(std::find(n.begin(), n.end(), w) - n.begin());
  };

  // Faces: after arriving at v from u, leave along the edge just clockwise of v->u, which keeps
  // the face on the left.
  std::set<std::pair<int, int>> done;
  for (const auto& [v0, w0] : edges) {
    for (const auto& start : {std::make_pair(v0, w0), std::make_pair(w0, v0)}) {
      if (done.count(start)) continue;
      std::vector<int> loop;
      double area2 = 0.0;
      std::pair<int, int> h = start;
      while (!done.count(h)) {
        done.insert(h);
        loop.push_back(h.first);
        const Vec2& p = P[static_cast<std::size_t>(h.first)];
        const Vec2& q = P[static_cast<std::size_t>(h.second)];
        area2 += p.x() * q.y() - p.y() * q.x();
        const std::vector<int>& n = nbr[static_cast<std::size_t>(h.second)];
        const std::size_t k = position(h.second, h.first);
        h = {h.second, n[(k + n.size() - 1) % n.size()]};
      }
      if (area2 > 0.0) {
        out.faces.push_back(std::move(loop));
      } else {
        ++out.unbounded_faces;
      }
    }
  }
  return out;
}

}  // namespace morphkit
