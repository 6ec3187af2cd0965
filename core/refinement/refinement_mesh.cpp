// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/refinement/refinement_mesh.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <string>

#include "core/errors.h"
#include "core/geometry/clearly_positive.h"
#include "core/geometry/compatible_corner_angle.h"
#include "core/geometry/mean_loop_edge_length.h"
#include "core/geometry/pi.h"
#include "core/geometry/triangle_angles.h"
#include "core/geometry/triangle_min_angle.h"
#include "core/refinement/angles_improve.h"
#include "core/triangulation/check_compatible_mesh.h"
#include "core/triangulation/mesh_loops.h"

namespace morphkit {
namespace {

void add_angles(const Vec2& a, const Vec2& b, const Vec2& c, std::vector<double>& out) {
  for (const double x : triangle_angles(a, b, c)) out.push_back(x * kDegrees);
}

}  // namespace

RefinementMesh::RefinementMesh(const CompatibleMesh& mesh) {
  const MeshValidity validity = check_compatible_mesh(mesh);
  if (!validity.ok) throw InvalidInput("not a valid compatible mesh: " + validity.problem);
  const int nv = static_cast<int>(mesh.source.rows());
  for (int v = 0; v < nv; ++v) {
    pos_[0].push_back(mesh.source.row(v).transpose());
    pos_[1].push_back(mesh.target.row(v).transpose());
  }
  vertex_tris_.resize(nv);
  for (Eigen::Index f = 0; f < mesh.triangles.rows(); ++f)
    add_triangle({mesh.triangles(f, 0), mesh.triangles(f, 1), mesh.triangles(f, 2)});
  loops_ = mesh_loops(mesh);
  on_boundary_.assign(nv, 0);
  for (const auto& loop : loops_)
    for (const int v : loop) on_boundary_[v] = 1;
  num_input_ = mesh.num_input_vertices;
  for (int side = 0; side < 2; ++side)
    min_spacing_[side] = 1e-4 * mean_loop_edge_length(loops_, pos_[side]);
}

CompatibleMesh RefinementMesh::mesh() const {
  CompatibleMesh m;
  const int nv = num_vertices();
  m.source.resize(nv, 2);
  m.target.resize(nv, 2);
  for (int v = 0; v < nv; ++v) {
    m.source.row(v) = pos_[0][v].transpose();
    m.target.row(v) = pos_[1][v].transpose();
  }
  m.triangles.resize(num_triangles(), 3);
  for (int t = 0; t < num_triangles(); ++t)
    for (int k = 0; k < 3; ++k) m.triangles(t, k) = tris_[t][k];
  m.boundary = loops_[0];
  m.holes.assign(loops_.begin() + 1, loops_.end());
  m.num_input_vertices = num_input_;
  return m;
}

std::array<double, 3> RefinementMesh::triangle_angles(int side, int t) const {
  const auto& [a, b, c] = tris_[t];
  const auto& P = pos_[side];
  const std::array<double, 3> r = morphkit::triangle_angles(P[a], P[b], P[c]);
  return {r[0] * kDegrees, r[1] * kDegrees, r[2] * kDegrees};
}

double RefinementMesh::triangle_min_angle(int side, int t) const {
  const auto& [a, b, c] = tris_[t];
  const auto& P = pos_[side];
  return morphkit::triangle_min_angle(P[a], P[b], P[c]) * kDegrees;
}

double RefinementMesh::longest_edge() const {
  double longest = 0.0;
  for (const auto& tri : tris_)
    for (int k = 0; k < 3; ++k)
      for (const auto& P : pos_)
        longest = std::max(longest, (P[tri[k]] - P[tri[(k + 1) % 3]]).norm());
  return longest;
}

double RefinementMesh::min_angle(int side) const {
  double m = 180.0;
  for (int t = 0; t < num_triangles(); ++t) m = std::min(m, triangle_min_angle(side, t));
  return m;
}

double RefinementMesh::interior_angle(int side, int v) const {
  // The sum of the triangle corners at v (so that where one triangle fills the corner, the limit
  // equals that triangle's angle bit for bit).
  double interior = 0.0;
  const auto& P = pos_[side];
  for (const int t : vertex_tris_[v]) {
    const auto& tri = tris_[t];
    const int k = tri[0] == v ? 0 : tri[1] == v ? 1 : 2;
    interior += angle_between(P[tri[(k + 1) % 3]] - P[v], P[tri[(k + 2) % 3]] - P[v]) * kDegrees;
  }
  return interior;
}

double RefinementMesh::corner_limit(int side) const {
  double limit = 180.0;
  for (const auto& loop : loops_)
    for (const int v : loop) limit = std::min(limit, interior_angle(side, v));
  return limit;
}

double RefinementMesh::compatible_corner_limit() const {
  double limit = 180.0;
  for (const auto& loop : loops_)
    for (const int v : loop)
      limit = std::min(limit, compatible_corner_angle(interior_angle(0, v), interior_angle(1, v)));
  return limit;
}

int RefinementMesh::third_vertex(int t, int a, int b) const {
  for (const int v : tris_[t])
    if (v != a && v != b) return v;
  return -1;
}

std::array<int, 2> RefinementMesh::edge_triangles(int a, int b) const {
  std::array<int, 2> r{-1, -1};
  for (const int t : vertex_tris_[a]) {
    const auto& tri = tris_[t];
    for (int k = 0; k < 3; ++k) {
      if (tri[k] == a && tri[(k + 1) % 3] == b) r[0] = t;
      if (tri[k] == b && tri[(k + 1) % 3] == a) r[1] = t;
    }
  }
  return r;
}

std::vector<int> RefinementMesh::neighbours(int v) const {
  std::vector<int> out;
  for (const int t : vertex_tris_[v])
    for (const int u : tris_[t])
      if (u != v) out.push_back(u);
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

void RefinementMesh::replace_triangle(int t, const std::array<int, 3>& tri) {
  for (const int v : tris_[t]) {
    auto& list = vertex_tris_[v];
    list.erase(std::find(list.begin(), list.end(), t));
  }
  tris_[t] = tri;
  for (const int v : tri) vertex_tris_[v].push_back(t);
}

void RefinementMesh::remove_triangle(int t) {
  for (const int v : tris_[t]) {
    auto& list = vertex_tris_[v];
    list.erase(std::find(list.begin(), list.end(), t));
  }
  const int last = num_triangles() - 1;
  if (t != last) {
    tris_[t] = tris_[last];
    for (const int v : tris_[t]) {
      auto& list = vertex_tris_[v];
      *std::find(list.begin(), list.end(), last) = t;
    }
  }
  tris_.pop_back();
}

int RefinementMesh::add_triangle(const std::array<int, 3>& tri) {
  tris_.push_back(tri);
  const int t = num_triangles() - 1;
  for (const int v : tri) vertex_tris_[v].push_back(t);
  return t;
}

int RefinementMesh::add_vertex(const Vec2& s, const Vec2& t) {
  pos_[0].push_back(s);
  pos_[1].push_back(t);
  vertex_tris_.emplace_back();
  on_boundary_.push_back(0);
  return num_vertices() - 1;
}

std::optional<RefinementMesh::FlipQuad> RefinementMesh::flip_quad(int a, int b) const {
  const auto [t1, t2] = edge_triangles(a, b);
  if (t1 < 0 || t2 < 0) return std::nullopt;
  const int c = third_vertex(t1, a, b), d = third_vertex(t2, a, b);
  if (edge_triangles(c, d)[0] >= 0 || edge_triangles(d, c)[0] >= 0) return std::nullopt;
  // t1 = (a, b, c) and t2 = (b, a, d) become (c, a, d) and (d, b, c): positive exactly when the
  // quadrilateral a, d, b, c is strictly convex.
  for (const auto& P : pos_)
    if (!clearly_positive(P[c], P[a], P[d]) || !clearly_positive(P[d], P[b], P[c]))
      return std::nullopt;
  return FlipQuad{t1, t2, c, d};
}

bool RefinementMesh::try_flip(int a, int b) {
  const auto quad = flip_quad(a, b);
  if (!quad) return false;
  const auto [t1, t2, c, d] = *quad;
  std::vector<double> before, after;
  for (const auto& P : pos_) {
    add_angles(P[a], P[b], P[c], before);
    add_angles(P[b], P[a], P[d], before);
    add_angles(P[c], P[a], P[d], after);
    add_angles(P[d], P[b], P[c], after);
  }
  if (!angles_improve(after, before)) return false;
  replace_triangle(t1, {c, a, d});
  replace_triangle(t2, {d, b, c});
  return true;
}

bool RefinementMesh::try_flip_adapting(
    int a, int b, const std::function<void(const std::array<int, 4>&)>& adapt) {
  const auto flip = flip_quad(a, b);
  if (!flip) return false;
  const auto [t1, t2, c, d] = *flip;
  const std::array<int, 4> quad{a, b, c, d};
  std::vector<int> region;
  for (const int v : quad)
    region.insert(region.end(), vertex_tris_[v].begin(), vertex_tris_[v].end());
  std::sort(region.begin(), region.end());
  region.erase(std::unique(region.begin(), region.end()), region.end());
  const auto angles = [&] {
    std::vector<double> out;
    for (const auto& P : pos_)
      for (const int t : region) add_angles(P[tris_[t][0]], P[tris_[t][1]], P[tris_[t][2]], out);
    return out;
  };
  const std::vector<double> before = angles();
  std::array<Vec2, 8> saved;
  for (int k = 0; k < 4; ++k) {
    saved[k] = pos_[0][quad[k]];
    saved[4 + k] = pos_[1][quad[k]];
  }
  const std::array<int, 3> old1 = tris_[t1], old2 = tris_[t2];
  replace_triangle(t1, {c, a, d});
  replace_triangle(t2, {d, b, c});
  adapt(quad);
  // The four vertices' moves stay within their rings, which lie inside the region.
  if (angles_improve(angles(), before)) return true;
  replace_triangle(t1, old1);
  replace_triangle(t2, old2);
  for (int k = 0; k < 4; ++k) {
    pos_[0][quad[k]] = saved[k];
    pos_[1][quad[k]] = saved[4 + k];
  }
  return false;
}

bool RefinementMesh::flip(int a, int b) {
  const auto quad = flip_quad(a, b);
  if (!quad) return false;
  const auto [t1, t2, c, d] = *quad;
  replace_triangle(t1, {c, a, d});
  replace_triangle(t2, {d, b, c});
  return true;
}

int RefinementMesh::flip_edges(std::vector<std::array<int, 2>> stack) {
  int flips = 0;
  // Each flip strictly raises the sorted angle vector of its quad, so this terminates; the cap
  // only guards against rounding pathologies.
  const long long cap = 100LL * (num_triangles() + 10);
  for (long long step = 0; !stack.empty() && step < cap; ++step) {
    const auto [a, b] = stack.back();
    stack.pop_back();
    if (!try_flip(a, b)) continue;
    ++flips;
    // The quad's four outer edges may now be flippable.
    for (const int v : {a, b}) {
      for (const int t : vertex_tris_[v]) {
        const auto& tri = tris_[t];
        for (int k = 0; k < 3; ++k) {
          const int x = tri[k], y = tri[(k + 1) % 3];
          if (x != v && y != v) stack.push_back({x, y});
        }
      }
    }
  }
  return flips;
}

int RefinementMesh::flip_all() {
  std::vector<std::array<int, 2>> stack;
  for (int t = num_triangles() - 1; t >= 0; --t)
    for (int k = 2; k >= 0; --k)
      if (tris_[t][k] < tris_[t][(k + 1) % 3])
        stack.push_back({tris_[t][k], tris_[t][(k + 1) % 3]});
  return flip_edges(std::move(stack));
}

int RefinementMesh::split_edge(int a, int b) {
  auto [t1, t2] = edge_triangles(a, b);
  if (t1 < 0 && t2 < 0) {
    throw InvalidInput("split_edge: " + std::to_string(a) + "-" + std::to_string(b) +
                       " is not an edge");
  }
  if (t1 < 0) {  // orient so that t1 holds a->b
    std::swap(a, b);
    std::swap(t1, t2);
  }
  const int c = third_vertex(t1, a, b);
  const int d = t2 >= 0 ? third_vertex(t2, a, b) : -1;
  const Vec2 mid[2] = {0.5 * (pos_[0][a] + pos_[0][b]), 0.5 * (pos_[1][a] + pos_[1][b])};
  // The halves of a sliver can round to a zero or negative area: then the split is refused.
  for (int side = 0; side < 2; ++side) {
    const auto& P = pos_[side];
    if (!(orient2(P[a], mid[side], P[c]) > 0.0 && orient2(mid[side], P[b], P[c]) > 0.0)) return -1;
    if (d >= 0 && !(orient2(P[b], mid[side], P[d]) > 0.0 && orient2(mid[side], P[a], P[d]) > 0.0))
      return -1;
  }
  const int m = add_vertex(mid[0], mid[1]);
  replace_triangle(t1, {a, m, c});
  add_triangle({m, b, c});
  if (t2 >= 0) {
    replace_triangle(t2, {b, m, d});
    add_triangle({m, a, d});
  } else {
    on_boundary_[m] = 1;
    std::vector<int>& loop = loops_[loop_of(a)];
    const int n = static_cast<int>(loop.size());
    for (int i = 0; i < n; ++i) {
      const int u = loop[i], w = loop[(i + 1) % n];
      if ((u == a && w == b) || (u == b && w == a)) {
        loop.insert(loop.begin() + i + 1, m);
        break;
      }
    }
  }
  return m;
}

int RefinementMesh::insert_in_triangle(int t, const std::array<double, 3>& w) {
  // Plain variables, not a structured binding: clang 14 cannot capture those in a lambda.
  const int a = tris_[t][0], b = tris_[t][1], c = tris_[t][2];
  const auto at = [&](int side) {
    const auto& P = pos_[side];
    return Vec2(w[0] * P[a] + w[1] * P[b] + w[2] * P[c]);
  };
  for (int side = 0; side < 2; ++side) {
    const auto& P = pos_[side];
    const Vec2 p = at(side);
    if (!(orient2(P[a], P[b], p) > 0.0 && orient2(P[b], P[c], p) > 0.0 &&
          orient2(P[c], P[a], p) > 0.0))
      return -1;  // rounding put the point on an edge of a sliver
  }
  const int m = add_vertex(at(0), at(1));
  replace_triangle(t, {a, b, m});
  add_triangle({b, c, m});
  add_triangle({c, a, m});
  return m;
}

bool RefinementMesh::move_vertex(int side, int v, const Vec2& p) {
  if (on_boundary_[v] && v < num_input_) return false;
  const auto& P = pos_[side];
  for (const int t : vertex_tris_[v]) {
    std::array<Vec2, 3> q;
    for (int k = 0; k < 3; ++k) q[k] = tris_[t][k] == v ? p : P[tris_[t][k]];
    if (!(orient2(q[0], q[1], q[2]) > 0.0)) return false;
  }
  pos_[side][v] = p;
  return true;
}

bool RefinementMesh::set_positions(int side, std::vector<Vec2> positions) {
  if (positions.size() != pos_[side].size()) return false;
  for (int v = 0; v < num_input_; ++v)
    if (on_boundary_[v] && positions[v] != pos_[side][v]) return false;
  for (const auto& [a, b, c] : tris_)
    if (!(orient2(positions[a], positions[b], positions[c]) > 0.0)) return false;
  pos_[side] = std::move(positions);
  return true;
}

std::array<int, 2> RefinementMesh::boundary_neighbours(int v) const {
  const std::vector<int>& loop = loops_[loop_of(v)];
  const int n = static_cast<int>(loop.size());
  const int i = static_cast<int>(std::find(loop.begin(), loop.end(), v) - loop.begin());
  return {loop[(i + n - 1) % n], loop[(i + 1) % n]};
}

int RefinementMesh::loop_of(int v) const {
  for (std::size_t l = 0; l < loops_.size(); ++l)
    if (std::find(loops_[l].begin(), loops_[l].end(), v) != loops_[l].end())
      return static_cast<int>(l);
  throw InvalidInput("vertex " + std::to_string(v) + " is on no boundary loop");
}

int RefinementMesh::try_collapse(int v, int u) { return collapse(v, u, nullptr, nullptr); }

int RefinementMesh::collapse_if(int v, int u, const std::function<bool(int, int)>& edge_ok) {
  return collapse(v, u, &edge_ok, nullptr);
}

int RefinementMesh::try_collapse_keeping(int v, int u, const std::array<double, 2>& floor,
                                         double max_edge) {
  if (!(max_edge > 0.0)) return collapse(v, u, nullptr, &floor);
  const std::function<bool(int, int)> short_enough = [&](int a, int b) {
    return (pos_[0][a] - pos_[0][b]).norm() <= max_edge &&
           (pos_[1][a] - pos_[1][b]).norm() <= max_edge;
  };
  return collapse(v, u, &short_enough, &floor);
}

int RefinementMesh::collapse(int v, int u, const std::function<bool(int, int)>* edge_ok,
                             const std::array<double, 2>* floor) {
  if (v < num_input_ || u == v) return -1;
  // A boundary Steiner point goes only along its boundary (onto a boundary neighbour, with the
  // floor rule): it lies on the straight input edge between its two boundary neighbours, so the
  // boundary keeps its shape.
  const bool boundary = on_boundary_[v] != 0;
  if (boundary && !floor) return -1;
  const auto [t1, t2] = edge_triangles(v, u);
  if (boundary ? (t1 >= 0) == (t2 >= 0) : (t1 < 0 || t2 < 0)) return -1;
  // Link condition: the only common neighbours are the vertices across the edge.
  const std::vector<int> nv = neighbours(v), nu = neighbours(u);
  std::vector<int> common;
  std::set_intersection(nv.begin(), nv.end(), nu.begin(), nu.end(), std::back_inserter(common));
  std::vector<int> across;
  for (const int t : {t1, t2})
    if (t >= 0) across.push_back(third_vertex(t, u, v));
  std::sort(across.begin(), across.end());
  if (common != across) return -1;

  if (edge_ok) {
    for (const int w : nv)
      if (w != u && !(*edge_ok)(u, w)) return -1;
  }
  double before = 180.0, after = 180.0;
  for (int side = 0; side < 2; ++side) {
    const auto& P = pos_[side];
    for (const int w : {u, v})
      for (const int t : vertex_tris_[w]) {
        const auto& [a, b, e] = tris_[t];
        before = std::min(before, morphkit::triangle_min_angle(P[a], P[b], P[e]) * kDegrees);
      }
    // The triangles around u afterwards: u's own (but t1, t2) and v's with v replaced by u.
    double after_side = 180.0;
    for (const int w : {u, v})
      for (const int t : vertex_tris_[w]) {
        if (t == t1 || t == t2) continue;
        std::array<int, 3> tri = tris_[t];
        for (int& x : tri)
          if (x == v) x = u;
        const auto& [a, b, e] = tri;
        if (w == v && !clearly_positive(P[a], P[b], P[e])) return -1;
        after_side =
            std::min(after_side, morphkit::triangle_min_angle(P[a], P[b], P[e]) * kDegrees);
      }
    if (floor && !(after_side >= (*floor)[side])) return -1;
    after = std::min(after, after_side);
  }
  if (!edge_ok && !floor && !(after > before + kAngleTie)) return -1;

  const std::vector<int> around = vertex_tris_[v];
  for (const int t : around) {
    if (t == t1 || t == t2) continue;
    std::array<int, 3> tri = tris_[t];
    for (int& x : tri)
      if (x == v) x = u;
    replace_triangle(t, tri);
  }
  remove_triangle(std::max(t1, t2));
  if (std::min(t1, t2) >= 0) remove_triangle(std::min(t1, t2));
  if (boundary) {
    std::vector<int>& loop = loops_[loop_of(v)];
    loop.erase(std::find(loop.begin(), loop.end(), v));
  }
  // The last vertex moves into slot v.
  const int last = num_vertices() - 1;
  int result = u;
  if (v != last) {
    for (int side = 0; side < 2; ++side) pos_[side][v] = pos_[side][last];
    vertex_tris_[v] = vertex_tris_[last];
    on_boundary_[v] = on_boundary_[last];
    for (const int t : vertex_tris_[v])
      for (int& x : tris_[t])
        if (x == last) x = v;
    for (auto& loop : loops_)
      for (int& b : loop)
        if (b == last) b = v;
    if (u == last) result = v;
  }
  for (auto& P : pos_) P.pop_back();
  vertex_tris_.pop_back();
  on_boundary_.pop_back();
  return result;
}

}  // namespace morphkit
