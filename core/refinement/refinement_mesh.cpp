// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/refinement/refinement_mesh.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <string>

#include "core/errors.h"
#include "core/refinement/polish_angles.h"
#include "core/triangulation/check_compatible_mesh.h"
#include "core/triangulation/mean_value_mapping.h"

namespace morphkit {
namespace {

constexpr double kDegrees = 180.0 / 3.14159265358979323846;
// Angle differences below this (degrees) count as ties, so that rounding cannot make two
// operations undo each other forever; the smallest angle itself is compared exactly.
constexpr double kTie = 1e-9;

double corner(const Vec2& a, const Vec2& b, const Vec2& c) {
  return angle_between(b - a, c - a) * kDegrees;
}

void add_angles(const Vec2& a, const Vec2& b, const Vec2& c, std::vector<double>& out) {
  out.push_back(corner(a, b, c));
  out.push_back(corner(b, c, a));
  out.push_back(corner(c, a, b));
}

// Is `after` better than `before` (same length)? Sorted ascending, compared lexicographically:
// the smallest angle must not drop at all, later ones are compared with a tie tolerance.
bool better(std::vector<double> after, std::vector<double> before) {
  std::sort(after.begin(), after.end());
  std::sort(before.begin(), before.end());
  if (after.empty() || after.size() != before.size() || after[0] < before[0]) return false;
  for (std::size_t i = 0; i < after.size(); ++i) {
    if (after[i] > before[i] + kTie) return true;
    if (after[i] < before[i] - kTie) return false;
  }
  return false;
}

// A triangle counts as positive only with some margin relative to its size, so that the
// double-precision check of check_compatible_mesh() (and the JSON round trip) agrees.
bool positive(const Vec2& a, const Vec2& b, const Vec2& c) {
  const double scale = std::max({(b - a).squaredNorm(), (c - b).squaredNorm(), (a - c).squaredNorm()});
  return orient2(a, b, c) > 1e-12 * scale;
}

// The squared mean-ratio shape measure (l0^2 + l1^2 + l2^2) / (2 sqrt(3) area) of a
// counter-clockwise triangle: 4 when equilateral, infinite when degenerate or clockwise.
double shape_energy(const Vec2& a, const Vec2& b, const Vec2& c) {
  if (!positive(a, b, c)) return HUGE_VAL;
  const double e = ((b - a).squaredNorm() + (c - b).squaredNorm() + (a - c).squaredNorm()) /
                   (std::sqrt(3.0) * orient2(a, b, c));
  return e * e;
}

// Up to `rounds` steps from `best` along the central-difference gradient of f (step h), up
// (sign +1) or down (sign -1): each from `step` halving down to `min_step`, the first point
// that try_point() accepts (try_point() updates `best`); stops when no step is accepted.
template <class F, class Try>
void follow_gradient(const F& f, const Try& try_point, const Vec2& best, double sign, int rounds,
                     double h, double step, double min_step) {
  for (int round = 0; round < rounds; ++round) {
    const Vec2 g(f(best + Vec2(h, 0)) - f(best - Vec2(h, 0)),
                 f(best + Vec2(0, h)) - f(best - Vec2(0, h)));
    if (!(g.norm() > 0.0) || !std::isfinite(g.norm())) return;
    const Vec2 dir = sign * g.normalized();
    bool stepped = false;
    for (double s = step; s > min_step && !stepped; s *= 0.5)
      stepped = try_point(Vec2(best + s * dir));
    if (!stepped) return;
  }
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
  boundary_ = mesh.boundary;
  on_boundary_.assign(nv, 0);
  for (const int v : boundary_) on_boundary_[v] = 1;
  num_input_ = mesh.num_input_vertices;
  for (int side = 0; side < 2; ++side) {
    double sum = 0.0;
    for (std::size_t i = 0; i < boundary_.size(); ++i)
      sum += (pos_[side][boundary_[i]] - pos_[side][boundary_[(i + 1) % boundary_.size()]]).norm();
    min_spacing_[side] = 1e-4 * sum / static_cast<double>(boundary_.size());
  }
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
  m.boundary = boundary_;
  m.num_input_vertices = num_input_;
  return m;
}

std::array<double, 3> RefinementMesh::triangle_angles(int side, int t) const {
  const auto& [a, b, c] = tris_[t];
  const auto& P = pos_[side];
  return {corner(P[a], P[b], P[c]), corner(P[b], P[c], P[a]), corner(P[c], P[a], P[b])};
}

double RefinementMesh::triangle_min_angle(int side, int t) const {
  const auto& [a, b, c] = tris_[t];
  const auto& P = pos_[side];
  return std::min({corner(P[a], P[b], P[c]), corner(P[b], P[c], P[a]), corner(P[c], P[a], P[b])});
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
    interior += corner(P[v], P[tri[(k + 1) % 3]], P[tri[(k + 2) % 3]]);
  }
  return interior;
}

double RefinementMesh::corner_limit(int side) const {
  double limit = 180.0;
  for (const int v : boundary_) limit = std::min(limit, interior_angle(side, v));
  return limit;
}

double RefinementMesh::compatible_corner_limit() const {
  double limit = 180.0;
  for (const int v : boundary_) {
    const double a = interior_angle(0, v), b = interior_angle(1, v);
    // Every corner is below 180 degrees: k > max(a, b) / 180.
    const int k_min = static_cast<int>(std::floor(std::max(a, b) / 180.0)) + 1;
    double best = 0.0;
    for (int k = k_min; k <= k_min + 64; ++k) {
      const double x = a / k, y = b / k;
      best = std::max(best, std::min({x, y, (180.0 - x) / 2.0, (180.0 - y) / 2.0}));
    }
    limit = std::min(limit, best);
  }
  return limit;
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
  const auto third = [&](int t) {
    for (const int v : tris_[t])
      if (v != a && v != b) return v;
    return -1;
  };
  const int c = third(t1), d = third(t2);
  if (edge_triangles(c, d)[0] >= 0 || edge_triangles(d, c)[0] >= 0) return std::nullopt;
  // t1 = (a, b, c) and t2 = (b, a, d) become (c, a, d) and (d, b, c): positive exactly when the
  // quadrilateral a, d, b, c is strictly convex.
  for (const auto& P : pos_)
    if (!positive(P[c], P[a], P[d]) || !positive(P[d], P[b], P[c])) return std::nullopt;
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
  if (!better(after, before)) return false;
  replace_triangle(t1, {c, a, d});
  replace_triangle(t2, {d, b, c});
  return true;
}

bool RefinementMesh::try_flip_and_smooth(int a, int b) {
  const auto flip = flip_quad(a, b);
  if (!flip) return false;
  const auto [t1, t2, c, d] = *flip;
  const std::array<int, 4> quad{a, b, c, d};
  std::vector<int> region;
  for (const int v : quad) region.insert(region.end(), vertex_tris_[v].begin(), vertex_tris_[v].end());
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
  for (int sweep = 0; sweep < 2; ++sweep)
    for (const int v : {c, d, a, b}) smooth_vertex(v);
  // smooth_vertex() only moves a vertex within its own ring, which lies inside the region.
  if (better(angles(), before)) return true;
  replace_triangle(t1, old1);
  replace_triangle(t2, old2);
  for (int k = 0; k < 4; ++k) {
    pos_[0][quad[k]] = saved[k];
    pos_[1][quad[k]] = saved[4 + k];
  }
  return false;
}

int RefinementMesh::flip_from(std::vector<std::array<int, 2>> stack) {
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
      if (tris_[t][k] < tris_[t][(k + 1) % 3]) stack.push_back({tris_[t][k], tris_[t][(k + 1) % 3]});
  return flip_from(std::move(stack));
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
  const auto third = [&](int t) {
    for (const int v : tris_[t])
      if (v != a && v != b) return v;
    return -1;
  };
  const int c = third(t1);
  const int d = t2 >= 0 ? third(t2) : -1;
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
    const int n = static_cast<int>(boundary_.size());
    for (int i = 0; i < n; ++i) {
      const int u = boundary_[i], w = boundary_[(i + 1) % n];
      if ((u == a && w == b) || (u == b && w == a)) {
        boundary_.insert(boundary_.begin() + i + 1, m);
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

bool RefinementMesh::smooth_side(int side, int v) {
  auto& P = pos_[side];
  const auto& ring = vertex_tris_[v];
  // Ring order: in each triangle (v, x, y) counter-clockwise, y follows x around v.
  std::vector<std::array<int, 2>> pairs;
  for (const int t : ring) {
    const auto& tri = tris_[t];
    const int k = tri[0] == v ? 0 : tri[1] == v ? 1 : 2;
    pairs.push_back({tri[(k + 1) % 3], tri[(k + 2) % 3]});
  }
  const auto angles_at = [&](const Vec2& p, std::vector<double>& out) {
    out.clear();
    bool ok = true;
    for (const auto& [x, y] : pairs) {
      ok = ok && positive(p, P[x], P[y]);
      add_angles(p, P[x], P[y], out);
    }
    return ok;
  };
  std::vector<double> best_angles, trial;
  angles_at(P[v], best_angles);
  Vec2 best = P[v];
  bool moved = false;
  const auto try_point = [&](const Vec2& p) {
    if (!std::isfinite(p.x()) || !std::isfinite(p.y())) return false;
    if (!angles_at(p, trial) || !better(trial, best_angles)) return false;
    best = p;
    best_angles = trial;
    moved = true;
    return true;
  };

  if (on_boundary_[v]) {
    // A boundary Steiner point slides along the straight boundary between its two boundary
    // neighbours, each mesh on its own: the shape stays, the spacing adapts.
    const int n = static_cast<int>(boundary_.size());
    const int i = static_cast<int>(std::find(boundary_.begin(), boundary_.end(), v) - boundary_.begin());
    const Vec2 a = P[boundary_[(i + n - 1) % n]], b = P[boundary_[(i + 1) % n]];
    const double len2 = (b - a).squaredNorm();
    if (!(len2 > 0.0) || std::abs(orient2(a, P[v], b)) > 1e-12 * len2) return false;
    const double s0 = (P[v] - a).dot(b - a) / len2;
    for (const double ds : {0.5 - s0, 0.1, -0.1, 0.04, -0.04, 0.01, -0.01}) {
      const double s = s0 + ds;
      // Angles do not see size: without the spacing floor a point could creep, sweep after
      // sweep, into a sharp corner.
      const double len = std::sqrt(len2);
      const bool spaced = s * len >= min_spacing_[side] && (1.0 - s) * len >= min_spacing_[side];
      if (s > 0.05 && s < 0.95 && spaced) try_point(a + s * (b - a));
    }
    if (moved) P[v] = best;
    return moved;
  }

  Vec2 laplace = Vec2::Zero(), weighted = Vec2::Zero(), bisectors = Vec2::Zero();
  double area = 0.0, shortest = HUGE_VAL;
  for (const auto& [x, y] : pairs) {
    laplace += P[x];
    shortest = std::min(shortest, (P[x] - P[v]).norm());
    const double a = orient2(P[v], P[x], P[y]);
    weighted += a * (P[v] + P[x] + P[y]) / 3.0;
    area += a;
    // Angle-based (Zhou-Shimada 2000): rotate v about neighbour x onto the bisector of the ring
    // polygon's angle at x, between its ring neighbours y (next) and the previous one.
    int prev = -1;
    for (const auto& [p, q] : pairs)
      if (q == x) prev = p;
    if (prev < 0) continue;
    const Vec2 to_next = P[y] - P[x], to_prev = P[prev] - P[x];
    const double half = 0.5 * ccw_angle(to_next, to_prev);
    const Vec2 u = to_next.normalized();
    const Vec2 dir(std::cos(half) * u.x() - std::sin(half) * u.y(),
                   std::sin(half) * u.x() + std::cos(half) * u.y());
    bisectors += P[x] + (P[v] - P[x]).norm() * dir;
  }
  const double n = static_cast<double>(pairs.size());
  const Vec2 origin = P[v];
  for (const Vec2& target : {Vec2(bisectors / n), Vec2(weighted / area), Vec2(laplace / n)}) {
    for (const double step : {1.0, 0.5, 0.25}) {
      if (try_point(origin + step * (target - origin))) break;
    }
  }
  // Then climb the smallest incident angle (its numerical gradient), the optimisation-based
  // smoothing that the heuristic positions above cannot replace near caps and needles.
  const auto smallest = [&](const Vec2& p) {
    double m = 180.0;
    for (const auto& [x, y] : pairs) {
      if (!positive(p, P[x], P[y])) return -1.0;
      m = std::min({m, corner(p, P[x], P[y]), corner(P[x], P[y], p), corner(P[y], p, P[x])});
    }
    return m;
  };
  const bool climb = *std::min_element(best_angles.begin(), best_angles.end()) < goal_[side];
  if (climb) {
    follow_gradient(smallest, try_point, best, +1.0, 4, 1e-7 * shortest, 0.25 * shortest,
                    1e-4 * shortest);
  }
  if (moved) P[v] = best;
  return moved;
}

bool RefinementMesh::smooth_vertex(int v) {
  if (on_boundary_[v] && v < num_input_) return false;
  const bool s = smooth_side(0, v);
  const bool t = smooth_side(1, v);
  return s || t;
}

int RefinementMesh::smooth_all(int sweeps) {
  int moves = 0;
  for (int s = 0; s < sweeps; ++s) {
    int here = 0;
    for (int v = 0; v < num_vertices(); ++v) here += smooth_vertex(v);
    moves += here;
    if (here == 0) break;
  }
  return moves;
}

bool RefinementMesh::remap_interior(int from_side) {
  const int to_side = 1 - from_side;
  std::vector<bool> interior(num_vertices());
  for (int v = 0; v < num_vertices(); ++v) interior[v] = !on_boundary_[v];
  std::vector<Vec2> moved = pos_[to_side];
  try {
    map_interior_vertices(tris_, pos_[from_side], interior, moved);
  } catch (const SolverError&) {
    return false;  // an optional improvement: keep the mesh as it is
  }
  return replace_if_better(to_side, std::move(moved));
}

bool RefinementMesh::replace_if_better(int side, std::vector<Vec2> moved) {
  double before = 180.0, after = 180.0;
  const auto& P = pos_[side];
  for (const auto& [a, b, c] : tris_) {
    if (!positive(moved[a], moved[b], moved[c])) return false;
    before = std::min({before, corner(P[a], P[b], P[c]), corner(P[b], P[c], P[a]), corner(P[c], P[a], P[b])});
    after = std::min({after, corner(moved[a], moved[b], moved[c]), corner(moved[b], moved[c], moved[a]),
                      corner(moved[c], moved[a], moved[b])});
  }
  if (!(after > before)) return false;
  pos_[side] = std::move(moved);
  return true;
}

bool RefinementMesh::polish_interior(int side, double goal_deg) {
  const auto& P = pos_[side];
  std::vector<bool> movable(num_vertices());
  for (int v = 0; v < num_vertices(); ++v) movable[v] = !on_boundary_[v];
  // Boundary Steiner points slide along the input edge they lie on, from its first corner
  // (start) along slide, the vector to its second corner.
  const int n = static_cast<int>(boundary_.size());
  std::vector<Vec2> slide(num_vertices(), Vec2::Zero());
  std::vector<int> start(num_vertices(), -1);
  for (int i = 0; i < n; ++i) {
    const int v = boundary_[i];
    if (v < num_input_) continue;
    int j = i, k = i;
    while (boundary_[j] >= num_input_) j = (j + n - 1) % n;
    while (boundary_[k] >= num_input_) k = (k + 1) % n;
    start[v] = boundary_[j];
    slide[v] = P[boundary_[k]] - P[boundary_[j]];
  }
  std::vector<Vec2> moved = polish_angles(tris_, P, movable, goal_deg, 60, slide);
  for (int v = 0; v < num_vertices(); ++v) {
    if (start[v] < 0 || moved[v] == P[v]) continue;
    const Vec2 c0 = P[start[v]], d = slide[v];
    moved[v] = c0 + (moved[v] - c0).dot(d) / d.squaredNorm() * d;  // back onto the edge line
  }
  for (int i = 0; i < n; ++i) {
    const int a = boundary_[i], b = boundary_[(i + 1) % n];
    if ((start[a] >= 0 || start[b] >= 0) && !((moved[b] - moved[a]).norm() >= min_spacing_[side]))
      return false;  // a boundary point slid into its neighbour
  }
  return replace_if_better(side, std::move(moved));
}

int RefinementMesh::try_collapse(int v, int u) { return collapse(v, u, nullptr, nullptr); }

int RefinementMesh::collapse_short(int v, int u, const std::function<bool(int, int)>& edge_ok) {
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
  const auto third = [&](int t) {
    for (const int w : tris_[t])
      if (w != u && w != v) return w;
    return -1;
  };
  // Link condition: the only common neighbours are the vertices across the edge.
  const std::vector<int> nv = neighbours(v), nu = neighbours(u);
  std::vector<int> common;
  std::set_intersection(nv.begin(), nv.end(), nu.begin(), nu.end(), std::back_inserter(common));
  std::vector<int> across;
  for (const int t : {t1, t2})
    if (t >= 0) across.push_back(third(t));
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
        before = std::min({before, corner(P[a], P[b], P[e]), corner(P[b], P[e], P[a]),
                           corner(P[e], P[a], P[b])});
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
        if (w == v && !positive(P[a], P[b], P[e])) return -1;
        after_side = std::min({after_side, corner(P[a], P[b], P[e]), corner(P[b], P[e], P[a]),
                               corner(P[e], P[a], P[b])});
      }
    if (floor && !(after_side >= (*floor)[side])) return -1;
    after = std::min(after, after_side);
  }
  if (!edge_ok && !floor && !(after > before + kTie)) return -1;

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
  if (boundary) boundary_.erase(std::find(boundary_.begin(), boundary_.end(), v));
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
    for (int& b : boundary_)
      if (b == last) b = v;
    if (u == last) result = v;
  }
  for (auto& P : pos_) P.pop_back();
  vertex_tris_.pop_back();
  on_boundary_.pop_back();
  return result;
}

int RefinementMesh::ideal_triangles(int v) const {
  if (!on_boundary_[v]) return 6;
  const double corner = 0.5 * (interior_angle(0, v) + interior_angle(1, v));
  return std::max(1, static_cast<int>(std::lround(corner / 60.0)));
}

bool RefinementMesh::try_valence_flip(int a, int b) {
  const auto quad = flip_quad(a, b);
  if (!quad) return false;
  const auto [t1, t2, c, d] = *quad;
  const auto deviation = [&](int v, int change) {
    const int k = static_cast<int>(vertex_tris_[v].size()) + change - ideal_triangles(v);
    return k * k;
  };
  const int before = deviation(a, 0) + deviation(b, 0) + deviation(c, 0) + deviation(d, 0);
  const int after = deviation(a, -1) + deviation(b, -1) + deviation(c, 1) + deviation(d, 1);
  // Shape: the squared mean-ratio measure of the two triangles, summed over both meshes.
  double shape_before = 0.0, shape_after = 0.0;
  for (const auto& P : pos_) {
    shape_before += shape_energy(P[a], P[b], P[c]) + shape_energy(P[b], P[a], P[d]);
    shape_after += shape_energy(P[c], P[a], P[d]) + shape_energy(P[d], P[b], P[c]);
  }
  if (after > before || (after == before && !(shape_after < shape_before * (1.0 - 1e-9))) ||
      (after < before && shape_after > 4.0 * shape_before))
    return false;
  replace_triangle(t1, {c, a, d});
  replace_triangle(t2, {d, b, c});
  return true;
}

int RefinementMesh::valence_flip_all() {
  int flips = 0;
  for (int sweep = 0; sweep < 10; ++sweep) {
    int here = 0;
    for (int t = 0; t < num_triangles(); ++t)
      for (int k = 0; k < 3; ++k) {
        const int a = tris_[t][k], b = tris_[t][(k + 1) % 3];
        if (a < b) here += try_valence_flip(a, b);
      }
    flips += here;
    if (here == 0) break;
  }
  return flips;
}

bool RefinementMesh::relax_vertex(int side, int v) {
  if (on_boundary_[v] && v < num_input_) return false;
  auto& P = pos_[side];
  const auto& ring = vertex_tris_[v];
  // The local energy: the sum over v's triangles of the squared mean-ratio shape measure
  // E = (l0^2 + l1^2 + l2^2) / (2 sqrt(3) area), 2 for an equilateral triangle and infinite
  // for a degenerate one (a barrier: no step can fold a triangle).
  const auto energy = [&](const Vec2& p) {
    double sum = 0.0;
    for (const int t : ring) {
      const auto& tri = tris_[t];
      const auto at = [&](int x) -> const Vec2& { return x == v ? p : P[x]; };
      sum += shape_energy(at(tri[0]), at(tri[1]), at(tri[2]));
    }
    return sum;
  };
  bool on_line = false;  // a boundary Steiner point, which moves along its boundary line
  Vec2 target = Vec2::Zero();
  if (on_boundary_[v]) {
    const int n = static_cast<int>(boundary_.size());
    const auto at = std::find(boundary_.begin(), boundary_.end(), v);
    const int i = static_cast<int>(at - boundary_.begin());
    target = 0.5 * (P[boundary_[(i + n - 1) % n]] + P[boundary_[(i + 1) % n]]);
    on_line = true;
  } else {
    double area = 0.0;
    for (const int t : ring) {
      const auto& [a, b, c] = tris_[t];
      const double w = orient2(P[a], P[b], P[c]);
      target += w * (P[a] + P[b] + P[c]) / 3.0;
      area += w;
    }
    if (!(area > 0.0)) return false;
    target /= area;
  }
  double shortest = HUGE_VAL;
  for (const int t : ring)
    for (const int x : tris_[t])
      if (x != v) shortest = std::min(shortest, (P[x] - P[v]).norm());
  Vec2 best = P[v];
  double best_e = energy(best);
  bool moved = false;
  const auto try_point = [&](const Vec2& p) {
    if (!std::isfinite(p.x()) || !std::isfinite(p.y())) return false;
    const double e = energy(p);
    if (!(e < best_e * (1.0 - 1e-12))) return false;
    best = p;
    best_e = e;
    moved = true;
    return true;
  };
  for (const double step : {1.0, 0.5, 0.25})
    if (try_point(P[v] + step * (target - P[v]))) break;
  // Then descend the energy along its numerical gradient (inside only: the measure does not see
  // size, and a boundary point that followed it could creep into a sharp corner).
  if (!on_line) {
    follow_gradient(energy, try_point, best, -1.0, 3, 1e-6 * shortest, 0.5 * shortest,
                    1e-3 * shortest);
  }
  if (moved) P[v] = best;
  return moved;
}

void RefinementMesh::improve_around(int v, int* flips, int* moves) {
  std::vector<int> region = neighbours(v);
  region.push_back(v);
  for (const int u : neighbours(v)) {
    const std::vector<int> more = neighbours(u);
    region.insert(region.end(), more.begin(), more.end());
  }
  std::sort(region.begin(), region.end());
  region.erase(std::unique(region.begin(), region.end()), region.end());
  const auto local_flips = [&] {
    std::vector<std::array<int, 2>> stack;
    for (const int u : region)
      for (const int t : vertex_tris_[u])
        for (int k = 0; k < 3; ++k) stack.push_back({tris_[t][k], tris_[t][(k + 1) % 3]});
    std::sort(stack.begin(), stack.end());
    stack.erase(std::unique(stack.begin(), stack.end()), stack.end());
    return flip_from(std::move(stack));
  };
  int f = local_flips(), m = 0;
  for (int sweep = 0; sweep < 3; ++sweep) {
    int here = 0;
    for (const int u : region) here += smooth_vertex(u);
    m += here;
    if (here == 0) break;
    f += local_flips();
  }
  if (flips) *flips += f;
  if (moves) *moves += m;
}

}  // namespace morphkit
