// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/triangulation/overlay_pair_triangulation.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>

#include "core/errors.h"
#include "core/geometry/pi.h"
#include "core/triangulation/cdt_cgal.h"

namespace morphkit {
namespace {

struct Diagonal {
  int a, b;
};

std::vector<std::array<int, 3>> triangulate(const std::vector<Vec2>& poly) {
  Points2 V(poly.size(), 2);
  for (size_t i = 0; i < poly.size(); ++i) V.row(i) = poly[i].transpose();
  const Triangles F = cdt_polygon(V);
  std::vector<std::array<int, 3>> out(F.rows());
  for (Eigen::Index t = 0; t < F.rows(); ++t) out[t] = {F(t, 0), F(t, 1), F(t, 2)};
  return out;
}

std::vector<Diagonal> diagonals(const std::vector<std::array<int, 3>>& tris, int n) {
  std::vector<Diagonal> out;
  for (const auto& t : tris)
    for (int k = 0; k < 3; ++k) {
      const int a = t[k], b = t[(k + 1) % 3];
      if (a < b && (b - a) != 1 && !(a == 0 && b == n - 1)) out.push_back({a, b});
    }
  return out;
}

// Chords (a, b) and (c, d) of a convex polygon cross iff their ends interleave in cyclic order.
bool interleave(const Diagonal& x, const Diagonal& y) {
  auto inside = [&](int v) { return x.a < v && v < x.b; };
  if (y.a == x.a || y.a == x.b || y.b == x.a || y.b == x.b) return false;
  return inside(y.a) != inside(y.b);
}

// Barycentric coordinates of g in triangle (a, b, c).
Eigen::Vector3d barycentric(const Vec2& g, const Vec2& a, const Vec2& b, const Vec2& c) {
  const double area = orient2(a, b, c);
  return {orient2(g, b, c) / area, orient2(a, g, c) / area, orient2(a, b, g) / area};
}

// Maps a point of the convex domain into `poly` through the triangle of `tris` that holds it.
Vec2 map_point(const Vec2& g, const std::vector<Vec2>& domain, const std::vector<Vec2>& poly,
               const std::vector<std::array<int, 3>>& tris) {
  int best = 0;
  double best_min = -1e300;
  Eigen::Vector3d best_w = Eigen::Vector3d::Constant(1.0 / 3.0);
  for (int t = 0; t < static_cast<int>(tris.size()); ++t) {
    const auto& f = tris[t];
    const Eigen::Vector3d w = barycentric(g, domain[f[0]], domain[f[1]], domain[f[2]]);
    if (w.minCoeff() > best_min) {
      best_min = w.minCoeff();
      best = t;
      best_w = w;
    }
  }
  const auto& f = tris[best];
  return best_w[0] * poly[f[0]] + best_w[1] * poly[f[1]] + best_w[2] * poly[f[2]];
}

}  // namespace

PairTriangulation overlay_pair_triangulation(const std::vector<Vec2>& p,
                                             const std::vector<Vec2>& q) {
  const int n = static_cast<int>(p.size());
  const auto tp = triangulate(p), tq = triangulate(q);
  const std::vector<Diagonal> dp = diagonals(tp, n), dq = diagonals(tq, n);

  // The common convex domain: points on a circle at slightly irregular angles, so that no three
  // chords meet in one point.
  std::vector<Vec2> domain(n);
  for (int i = 0; i < n; ++i) {
    const double jitter = 0.35 * std::fmod(i * 0.6180339887498949, 1.0);
    const double theta = 2.0 * kPi * (i + jitter) / n;
    domain[i] = Vec2(std::cos(theta), std::sin(theta));
  }

  // Vertices: 0..n-1 polygon corners, then crossings. Each chord keeps its crossings by parameter.
  std::vector<Vec2> in_domain = domain, in_p = p, in_q = q;
  std::vector<std::vector<std::pair<double, int>>> on_p(dp.size()), on_q(dq.size());
  // Crossings are numbered in an order that does not depend on which polygon is p, and each is
  // placed in the domain from the chord with the smaller key, so swapping p and q swaps the result.
  struct Crossing {
    std::array<int, 4> key;
    size_t i, j;
  };
  std::vector<Crossing> crossings;
  for (size_t i = 0; i < dp.size(); ++i)
    for (size_t j = 0; j < dq.size(); ++j)
      if (interleave(dp[i], dq[j])) {
        const std::array<int, 2> x{dp[i].a, dp[i].b}, y{dq[j].a, dq[j].b};
        const auto lo = std::min(x, y), hi = std::max(x, y);
        crossings.push_back({{lo[0], lo[1], hi[0], hi[1]}, i, j});
      }
  std::sort(crossings.begin(), crossings.end(),
            [](const Crossing& u, const Crossing& v) { return u.key < v.key; });
  for (const Crossing& x : crossings) {
    const Vec2 a = domain[dp[x.i].a], b = domain[dp[x.i].b];
    const Vec2 c = domain[dq[x.j].a], d = domain[dq[x.j].b];
    const double den = cross2(b - a, d - c);
    const double s = cross2(c - a, d - c) / den;
    const double r = cross2(c - a, b - a) / den;
    const bool p_first =
        std::array<int, 2>{dp[x.i].a, dp[x.i].b} == std::array<int, 2>{x.key[0], x.key[1]};
    const int id = static_cast<int>(in_domain.size());
    in_domain.push_back(p_first ? Vec2(a + s * (b - a)) : Vec2(c + r * (d - c)));
    in_p.push_back((1 - s) * p[dp[x.i].a] + s * p[dp[x.i].b]);
    in_q.push_back((1 - r) * q[dq[x.j].a] + r * q[dq[x.j].b]);
    on_p[x.i].emplace_back(s, id);
    on_q[x.j].emplace_back(r, id);
  }

  // Edges of the overlay, each labelled with the line it lies on (boundary edge or chord).
  std::map<std::pair<int, int>, int> line_of;  // undirected edge -> line id
  auto add_chain = [&](int a, int b, std::vector<std::pair<double, int>> cuts, int line) {
    std::sort(cuts.begin(), cuts.end());
    int prev = a;
    for (const auto& [t, v] : cuts) {
      line_of[{std::min(prev, v), std::max(prev, v)}] = line;
      prev = v;
    }
    line_of[{std::min(prev, b), std::max(prev, b)}] = line;
  };
  for (int i = 0; i < n; ++i) add_chain(i, (i + 1) % n, {}, i);
  for (size_t i = 0; i < dp.size(); ++i)
    add_chain(dp[i].a, dp[i].b, on_p[i], n + 2 * static_cast<int>(i));
  for (size_t j = 0; j < dq.size(); ++j)
    add_chain(dq[j].a, dq[j].b, on_q[j], n + 2 * static_cast<int>(j) + 1);
  // A chord that is a diagonal of both triangulations has no crossings and keeps one label.
  const int count = static_cast<int>(in_domain.size());
  std::vector<std::vector<int>> around(count);
  for (const auto& [e, line] : line_of) {
    around[e.first].push_back(e.second);
    around[e.second].push_back(e.first);
  }
  for (int v = 0; v < count; ++v) {
    auto key = [&](int w) {
      const Vec2 d = in_domain[w] - in_domain[v];
      return std::atan2(d.y(), d.x());
    };
    std::sort(around[v].begin(), around[v].end(), [&](int a, int b) { return key(a) < key(b); });
  }
  auto line = [&](int a, int b) { return line_of.at({std::min(a, b), std::max(a, b)}); };

  // Trace every face with the face on the left; keep the bounded (counter-clockwise) ones.
  PairTriangulation out;
  std::map<std::pair<int, int>, bool> used;
  for (int u = 0; u < count; ++u) {
    for (int v0 : around[u]) {
      if (used[{u, v0}]) continue;
      std::vector<int> face;
      int a = u, b = v0;
      while (!used[{a, b}]) {
        used[{a, b}] = true;
        face.push_back(a);
        const auto& nb = around[b];
        const int at = static_cast<int>(std::find(nb.begin(), nb.end(), a) - nb.begin());
        const int c = nb[(at + static_cast<int>(nb.size()) - 1) % nb.size()];
        a = b;
        b = c;
      }
      double area = 0;
      for (size_t k = 0; k < face.size(); ++k)
        area += cross2(in_domain[face[k]], in_domain[face[(k + 1) % face.size()]]);
      if (area <= 0) continue;
      const int m = static_cast<int>(face.size());
      bool flat = false;
      for (int k = 0; k < m; ++k)
        flat = flat || line(face[(k + m - 1) % m], face[k]) == line(face[k], face[(k + 1) % m]);
      if (!flat) {
        for (int k = 1; k + 1 < m; ++k) out.triangles.push_back({face[0], face[k], face[k + 1]});
        continue;
      }
      Vec2 g = Vec2::Zero();
      for (int v : face) g += in_domain[v];
      g /= m;
      const int id = static_cast<int>(in_domain.size());
      in_domain.push_back(g);
      in_p.push_back(map_point(g, domain, p, tp));
      in_q.push_back(map_point(g, domain, q, tq));
      for (int k = 0; k < m; ++k) out.triangles.push_back({id, face[k], face[(k + 1) % m]});
    }
  }
  for (const auto& t : out.triangles)
    if (!(orient2(in_p[t[0]], in_p[t[1]], in_p[t[2]]) > 0) ||
        !(orient2(in_q[t[0]], in_q[t[1]], in_q[t[2]]) > 0))
      throw SolverError(
          "compatible triangulation: the overlay fallback produced a degenerate triangle");
  out.steiner_first.assign(in_p.begin() + n, in_p.end());
  out.steiner_second.assign(in_q.begin() + n, in_q.end());
  return out;
}

}  // namespace morphkit
