// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/triangulation/polygon_visibility.h"

#include <algorithm>
#include <map>

#include "core/triangulation/cdt_cgal.h"

namespace morphkit {
namespace {

// A direction counts as inside a window only with this relative margin (sine of the angle), so
// that sight lines grazing a vertex are never taken as clear.
constexpr double kWindowMargin = 1e-9;

bool strictly_ccw(const Vec2& a, const Vec2& b) {
  return cross2(a, b) > kWindowMargin * a.norm() * b.norm();
}

bool inside_window(const Vec2& d, const Vec2& right, const Vec2& left) {
  return strictly_ccw(right, d) && strictly_ccw(d, left);
}

void set_bit(CandidateBits& bits, int i) { bits[i >> 6] |= std::uint64_t{1} << (i & 63); }

}  // namespace

PolygonVisibility::PolygonVisibility(std::vector<Vec2> polygon) : pts_(std::move(polygon)) {
  const int n = static_cast<int>(pts_.size());
  Points2 V(n, 2);
  for (int i = 0; i < n; ++i) V.row(i) = pts_[i].transpose();
  const Triangles F = cdt_polygon(V);
  tris_.resize(F.rows());
  for (Eigen::Index t = 0; t < F.rows(); ++t) tris_[t] = {F(t, 0), F(t, 1), F(t, 2)};

  neighbour_.assign(tris_.size(), {-1, -1, -1});
  vertex_tris_.assign(n, {});
  std::map<std::pair<int, int>, std::pair<int, int>> edge_owner;  // directed edge -> (tri, k)
  for (int t = 0; t < static_cast<int>(tris_.size()); ++t) {
    for (int k = 0; k < 3; ++k) {
      vertex_tris_[tris_[t][k]].push_back(t);
      const int a = tris_[t][(k + 1) % 3], b = tris_[t][(k + 2) % 3];
      auto twin = edge_owner.find({b, a});
      if (twin != edge_owner.end()) {
        neighbour_[t][k] = twin->second.first;
        neighbour_[twin->second.first][twin->second.second] = t;
      }
      edge_owner[{a, b}] = {t, k};
    }
  }

  tri_candidates_.assign(tris_.size(), {});
  auto add_candidate = [&](const Vec2& p, int t0, int t1) {
    const int id = static_cast<int>(candidates_.size());
    candidates_.push_back(p);
    candidate_tris_.push_back({t0, t1});
    tri_candidates_[t0].push_back(id);
    if (t1 >= 0) tri_candidates_[t1].push_back(id);
  };
  for (int t = 0; t < static_cast<int>(tris_.size()); ++t) {
    const Vec2& a = pts_[tris_[t][0]];
    const Vec2& b = pts_[tris_[t][1]];
    const Vec2& c = pts_[tris_[t][2]];
    add_candidate((a + b + c) / 3.0, t, -1);
    add_candidate((4.0 * a + b + c) / 6.0, t, -1);
    add_candidate((a + 4.0 * b + c) / 6.0, t, -1);
    add_candidate((a + b + 4.0 * c) / 6.0, t, -1);
    for (int k = 0; k < 3; ++k) {
      const int u = neighbour_[t][k];
      if (u > t)
        add_candidate(0.5 * (pts_[tris_[t][(k + 1) % 3]] + pts_[tris_[t][(k + 2) % 3]]), t, u);
    }
  }
}

// Enters triangle `tri` through its edge `entry_edge`, seen from `source` inside the window
// (right, left); reports the triangle and recurses across its two other edges.
template <class Visit>
void PolygonVisibility::walk(const Vec2& source, int tri, int entry_edge, Vec2 right, Vec2 left,
                             Visit&& visit) const {
  visit(tri, right, left, entry_edge);
  for (int k = 0; k < 3; ++k) {
    if (k == entry_edge) continue;
    const int next = neighbour_[tri][k];
    if (next < 0) continue;
    const Vec2 r = pts_[tris_[tri][(k + 1) % 3]] - source;
    const Vec2 l = pts_[tris_[tri][(k + 2) % 3]] - source;
    const Vec2 nr = strictly_ccw(right, r) ? r : right;
    const Vec2 nl = strictly_ccw(l, left) ? l : left;
    if (!strictly_ccw(nr, nl)) continue;
    int back = 0;
    while (neighbour_[next][back] != tri) ++back;
    walk(source, next, back, nr, nl, visit);
  }
}

template <class Visit>
void PolygonVisibility::walk_from_vertex(int v, Visit&& visit) const {
  for (int t : vertex_tris_[v]) {
    int k = 0;
    while (tris_[t][k] != v) ++k;
    visit(t, Vec2::Zero(), Vec2::Zero(), -1);  // the whole triangle is visible
    const int next = neighbour_[t][k];
    if (next < 0) continue;
    const Vec2 r = pts_[tris_[t][(k + 1) % 3]] - pts_[v];
    const Vec2 l = pts_[tris_[t][(k + 2) % 3]] - pts_[v];
    int back = 0;
    while (neighbour_[next][back] != t) ++back;
    walk(pts_[v], next, back, r, l, visit);
  }
}

template <class Visit>
void PolygonVisibility::walk_from_candidate(int c, Visit&& visit) const {
  const Vec2& s = candidates_[c];
  const auto [t0, t1] = candidate_tris_[c];
  for (int t : {t0, t1}) {
    if (t < 0) continue;
    visit(t, Vec2::Zero(), Vec2::Zero(), -1);
    for (int k = 0; k < 3; ++k) {
      const int next = neighbour_[t][k];
      if (next < 0 || next == t0 || next == t1) continue;
      const Vec2 r = pts_[tris_[t][(k + 1) % 3]] - s;
      const Vec2 l = pts_[tris_[t][(k + 2) % 3]] - s;
      if (!strictly_ccw(r, l)) continue;
      int back = 0;
      while (neighbour_[next][back] != t) ++back;
      walk(s, next, back, r, l, visit);
    }
  }
}

std::vector<int> PolygonVisibility::visible_vertices(int v) const {
  std::vector<int> out;
  const Vec2& s = pts_[v];
  walk_from_vertex(v, [&](int t, const Vec2& right, const Vec2& left, int entry) {
    if (entry < 0) {
      for (int w : tris_[t])
        if (w != v) out.push_back(w);
      return;
    }
    const int w = tris_[t][entry];
    if (inside_window(pts_[w] - s, right, left)) out.push_back(w);
  });
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

CandidateBits PolygonVisibility::candidates_visible_from_vertex(int v) const {
  CandidateBits bits((candidates_.size() + 63) / 64, 0);
  const Vec2& s = pts_[v];
  walk_from_vertex(v, [&](int t, const Vec2& right, const Vec2& left, int entry) {
    for (int c : tri_candidates_[t])
      if (entry < 0 || inside_window(candidates_[c] - s, right, left)) set_bit(bits, c);
  });
  return bits;
}

CandidateBits PolygonVisibility::candidates_visible_from_candidate(int c) const {
  CandidateBits bits((candidates_.size() + 63) / 64, 0);
  const Vec2& s = candidates_[c];
  walk_from_candidate(c, [&](int t, const Vec2& right, const Vec2& left, int entry) {
    for (int d : tri_candidates_[t])
      if (entry < 0 || inside_window(candidates_[d] - s, right, left)) set_bit(bits, d);
  });
  return bits;
}

}  // namespace morphkit
