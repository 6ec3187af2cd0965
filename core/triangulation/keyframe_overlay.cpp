// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/triangulation/keyframe_overlay.h"

#include <algorithm>
#include <array>
#include <limits>
#include <map>
#include <set>
#include <string>
#include <utility>

#include "core/errors.h"
#include "core/geometry/orient2d_sign.h"
#include "core/triangulation/segment_overlay.h"

namespace morphkit {
namespace {

Vec2 row(const Points2& V, int i) { return V.row(i).transpose(); }

// Position of p (in T's source plane) mapped into T's target: through the triangle whose
// barycentric coordinates of p have the largest minimum (the containing triangle, or for a point
// on an edge either neighbour: the map is continuous there).
Vec2 map_through(const CompatibleMesh& T, const Vec2& p) {
  double best = -std::numeric_limits<double>::infinity();
  Vec2 out = p;
  for (Eigen::Index f = 0; f < T.triangles.rows(); ++f) {
    const int a = T.triangles(f, 0), b = T.triangles(f, 1), c = T.triangles(f, 2);
    const Vec2 A = row(T.source, a), B = row(T.source, b), C = row(T.source, c);
    const double lo_x = std::min({A.x(), B.x(), C.x()}), hi_x = std::max({A.x(), B.x(), C.x()});
    const double lo_y = std::min({A.y(), B.y(), C.y()}), hi_y = std::max({A.y(), B.y(), C.y()});
    const double slack = 1e-9 * std::max(hi_x - lo_x, hi_y - lo_y);
    if (best >= 0.0 && (p.x() < lo_x - slack || p.x() > hi_x + slack || p.y() < lo_y - slack ||
                        p.y() > hi_y + slack)) {
      continue;  // cannot beat a containing triangle
    }
    const double area = orient2(A, B, C);  // > 0: T is valid
    const double wa = orient2(p, B, C) / area, wb = orient2(A, p, C) / area;
    const double wc = 1.0 - wa - wb;
    const double m = std::min({wa, wb, wc});
    if (m > best) {
      best = m;
      out = wa * row(T.target, a) + wb * row(T.target, b) + wc * row(T.target, c);
    }
  }
  return out;
}

// Index of the first corner of `loop` whose fan is strictly positive in every shape, or -1.
int fan_corner(const std::vector<int>& loop, const std::vector<Points2>& shapes) {
  const std::size_t m = loop.size();
  for (std::size_t i = 0; i < m; ++i) {
    bool ok = true;
    for (std::size_t j = 1; j + 1 < m && ok; ++j) {
      const int a = loop[i], b = loop[(i + j) % m], c = loop[(i + j + 1) % m];
      for (const Points2& V : shapes) {
        if (orient2d_sign(row(V, a), row(V, b), row(V, c)) <= 0) {
          ok = false;
          break;
        }
      }
    }
    if (ok) return static_cast<int>(i);
  }
  return -1;
}

// The outer loop of the triangles in the order of `input` (the pairwise meshes' boundary): the
// same input vertices, with any point that split a boundary edge in between.
std::vector<int> boundary_loop(const Triangles& F, const std::vector<int>& input) {
  std::set<std::pair<int, int>> directed;
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    for (int e = 0; e < 3; ++e) directed.insert({F(f, e), F(f, (e + 1) % 3)});
  }
  std::map<int, int> next;
  for (const auto& [a, b] : directed) {
    if (!directed.count({b, a})) next[a] = b;
  }
  std::vector<int> loop = {input[0]};
  for (std::size_t guard = 0; guard <= next.size(); ++guard) {
    const auto it = next.find(loop.back());
    if (it == next.end() || it->second == input[0]) break;
    loop.push_back(it->second);
  }
  // The triangles run counter-clockwise; clockwise input keeps its order: the reverse.
  const auto second = std::find(loop.begin(), loop.end(), input[1]);
  const auto last = std::find(loop.begin(), loop.end(), input.back());
  if (last < second) std::reverse(loop.begin() + 1, loop.end());
  return loop;
}

}  // namespace

KeyframeMesh keyframe_overlay(const std::vector<CompatibleMesh>& pairs,
                              KeyframeOverlayStats* stats) {
  if (pairs.empty()) throw InvalidInput("keyframe_overlay: no pairwise mesh");
  const CompatibleMesh& first = pairs[0];
  const int n = first.num_input_vertices;
  for (const CompatibleMesh& T : pairs) {
    if (!T.holes.empty()) throw InvalidInput("keyframe_overlay: meshes with holes");
    if (T.num_input_vertices != n || T.boundary != first.boundary ||
        !(T.source.topRows(n).array() == first.source.topRows(n).array()).all()) {
      throw InvalidInput("keyframe_overlay: the pairwise meshes do not share their first polygon");
    }
  }

  // Points: the input vertices, then each mesh's Steiner points (equal points once).
  std::vector<Vec2> points;
  for (int i = 0; i < n; ++i) points.push_back(row(first.source, i));
  std::map<std::pair<double, double>, int> index;
  for (int i = 0; i < n; ++i) index[{points[i].x(), points[i].y()}] = i;
  std::vector<std::vector<int>> global(pairs.size());     // global id of each mesh row
  std::vector<std::map<int, int>> own_row(pairs.size());  // mesh rows of global ids
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    const Points2& S = pairs[k].source;
    for (int r = 0; r < S.rows(); ++r) {
      const auto key = std::make_pair(S(r, 0), S(r, 1));
      const auto [it, added] = index.insert({key, static_cast<int>(points.size())});
      if (added) points.push_back(row(S, r));
      global[k].push_back(it->second);
      own_row[k][it->second] = r;
    }
  }
  std::set<std::array<int, 2>> unique;
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    const Triangles& F = pairs[k].triangles;
    for (Eigen::Index f = 0; f < F.rows(); ++f) {
      for (int e = 0; e < 3; ++e) {
        const int a = global[k][F(f, e)], b = global[k][F(f, (e + 1) % 3)];
        unique.insert({std::min(a, b), std::max(a, b)});
      }
    }
  }
  const SegmentOverlay overlay =
      segment_overlay(points, std::vector<std::array<int, 2>>(unique.begin(), unique.end()));

  // Every overlay vertex in every shape.
  const std::size_t K = pairs.size() + 1;
  const Eigen::Index nv = static_cast<Eigen::Index>(overlay.points.size());
  KeyframeMesh mesh;
  mesh.shapes.assign(K, Points2(nv, 2));
  for (Eigen::Index v = 0; v < nv; ++v) {
    const Vec2& p = overlay.points[static_cast<std::size_t>(v)];
    mesh.shapes[0].row(v) = p.transpose();
    for (std::size_t k = 0; k < pairs.size(); ++k) {
      const auto own = own_row[k].find(static_cast<int>(v));
      const Vec2 q =
          own != own_row[k].end() ? row(pairs[k].target, own->second) : map_through(pairs[k], p);
      mesh.shapes[k + 1].row(v) = q.transpose();
    }
  }

  // Triangles: each face as it is, fanned from a corner, or fanned from its centroid.
  std::vector<std::array<int, 3>> triangles;
  std::vector<std::vector<int>> centred;  // faces that get a centroid, in order
  for (const std::vector<int>& loop : overlay.faces) {
    const int m = static_cast<int>(loop.size());
    const int corner = m == 3 ? 0 : fan_corner(loop, mesh.shapes);
    if (corner < 0) {
      const int c = static_cast<int>(nv + static_cast<Eigen::Index>(centred.size()));
      centred.push_back(loop);
      for (int j = 0; j < m; ++j) triangles.push_back({c, loop[j], loop[(j + 1) % m]});
      continue;
    }
    for (int j = 1; j + 1 < m; ++j) {
      triangles.push_back({loop[corner], loop[(corner + j) % m], loop[(corner + j + 1) % m]});
    }
  }
  const Eigen::Index total = nv + static_cast<Eigen::Index>(centred.size());
  for (Points2& V : mesh.shapes) {
    Points2 grown(total, 2);
    grown.topRows(nv) = V;
    for (std::size_t c = 0; c < centred.size(); ++c) {
      Vec2 sum = Vec2::Zero();
      for (const int v : centred[c]) sum += row(V, v);
      grown.row(nv + static_cast<Eigen::Index>(c)) =
          (sum / static_cast<double>(centred[c].size())).transpose();
    }
    V = std::move(grown);
  }
  mesh.triangles.resize(static_cast<Eigen::Index>(triangles.size()), 3);
  for (std::size_t f = 0; f < triangles.size(); ++f) {
    for (int e = 0; e < 3; ++e) mesh.triangles(static_cast<Eigen::Index>(f), e) = triangles[f][e];
  }
  mesh.boundary = boundary_loop(mesh.triangles, first.boundary);
  mesh.num_input_vertices = n;
  if (stats) {
    stats->pair_steiner = static_cast<int>(points.size()) - n;
    stats->crossings = overlay.crossings;
    stats->centre_points = static_cast<int>(centred.size());
    stats->faces = static_cast<int>(overlay.faces.size());
  }
  return mesh;
}

}  // namespace morphkit
