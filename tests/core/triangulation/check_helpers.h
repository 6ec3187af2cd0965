// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Header-only helpers for the triangulation tests: polygon transforms, a valid-diagonal
/// predicate, segment and point tests against a polygon, the mesh of a pair triangulation, and the
/// reader of testdata/polygons/corpus.txt.
#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <locale>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/geometry/polygon.h"
#include "core/geometry/vec2.h"
#include "core/triangulation/check_compatible_mesh.h"
#include "core/triangulation/compatible_mesh.h"
#include "core/triangulation/convex_pair_triangulation.h"

namespace morphkit::test {

/// Polygon from a flat list x0 y0 x1 y1 ...
inline Points2 polygon(const std::vector<double>& xy) {
  Points2 P(static_cast<Eigen::Index>(xy.size() / 2), 2);
  for (Eigen::Index i = 0; i < P.rows(); ++i) {
    P(i, 0) = xy[2 * static_cast<std::size_t>(i)];
    P(i, 1) = xy[2 * static_cast<std::size_t>(i) + 1];
  }
  return P;
}

/// Row i of the result is row (i + k) mod n of P: the start vertex moved to P's row k.
inline Points2 rotate_start(const Points2& P, int k) {
  const Eigen::Index n = P.rows();
  Points2 R(n, 2);
  for (Eigen::Index i = 0; i < n; ++i) R.row(i) = P.row((i + k) % n);
  return R;
}

/// P traversed the other way round; row 0 stays first (row i is P's row (n - i) mod n).
inline Points2 reversed(const Points2& P) {
  const Eigen::Index n = P.rows();
  Points2 R(n, 2);
  for (Eigen::Index i = 0; i < n; ++i) R.row(i) = P.row((n - i) % n);
  return R;
}

/// Rotation by `degrees` about the origin, then scaling, then translation by (tx, ty).
inline Points2 transformed(const Points2& P, double degrees, double scale, double tx, double ty) {
  const double a = degrees * 3.14159265358979323846 / 180.0;
  const double c = std::cos(a);
  const double s = std::sin(a);
  Points2 R(P.rows(), 2);
  for (Eigen::Index i = 0; i < P.rows(); ++i) {
    R(i, 0) = scale * (c * P(i, 0) - s * P(i, 1)) + tx;
    R(i, 1) = scale * (s * P(i, 0) + c * P(i, 1)) + ty;
  }
  return R;
}

inline double orient(const Points2& P, Eigen::Index a, Eigen::Index b, Eigen::Index c) {
  return (P(b, 0) - P(a, 0)) * (P(c, 1) - P(a, 1)) - (P(b, 1) - P(a, 1)) * (P(c, 0) - P(a, 0));
}

/// Is the segment between vertices i and j of the counter-clockwise simple polygon P a valid
/// diagonal (interior to P, touching the boundary only at its endpoints)? O'Rourke's
/// Diagonalie + InCone, in double precision (fine for the hand-made coordinates it is used on).
inline bool is_valid_diagonal(const Points2& P, int i, int j) {
  const int n = static_cast<int>(P.rows());
  if (i == j || (i + 1) % n == j || (j + 1) % n == i) return false;
  auto between = [&](int a, int b, int c) {  // c on the closed segment ab, given collinear
    return std::min(P(a, 0), P(b, 0)) <= P(c, 0) && P(c, 0) <= std::max(P(a, 0), P(b, 0)) &&
           std::min(P(a, 1), P(b, 1)) <= P(c, 1) && P(c, 1) <= std::max(P(a, 1), P(b, 1));
  };
  auto intersect = [&](int a, int b, int c, int d) {
    const double d1 = orient(P, c, d, a), d2 = orient(P, c, d, b);
    const double d3 = orient(P, a, b, c), d4 = orient(P, a, b, d);
    if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0))) {
      return true;
    }
    return (d1 == 0 && between(c, d, a)) || (d2 == 0 && between(c, d, b)) ||
           (d3 == 0 && between(a, b, c)) || (d4 == 0 && between(a, b, d));
  };
  for (int k = 0; k < n; ++k) {
    const int k1 = (k + 1) % n;
    if (k == i || k == j || k1 == i || k1 == j) continue;
    if (intersect(i, j, k, k1)) return false;
  }
  auto in_cone = [&](int a, int b) {
    const int prev = (a + n - 1) % n;
    const int next = (a + 1) % n;
    if (orient(P, prev, a, next) >= 0) {  // convex (or flat) corner
      return orient(P, a, b, prev) > 0 && orient(P, b, a, next) > 0;
    }
    return !(orient(P, a, b, next) >= 0 && orient(P, b, a, prev) >= 0);
  };
  return in_cone(i, j) && in_cone(j, i);
}

/// The rows of P as points, and back.
inline std::vector<Vec2> points(const Points2& P) {
  std::vector<Vec2> out;
  for (Eigen::Index i = 0; i < P.rows(); ++i) out.emplace_back(P(i, 0), P(i, 1));
  return out;
}
inline Points2 matrix(const std::vector<Vec2>& pts) {
  Points2 P(static_cast<Eigen::Index>(pts.size()), 2);
  for (std::size_t i = 0; i < pts.size(); ++i)
    P.row(static_cast<Eigen::Index>(i)) = pts[i].transpose();
  return P;
}

/// The compatible mesh of a triangulation of the corresponding polygons p and q over local
/// indices (0..n-1 the polygon vertices, then the Steiner points steiner_p in p, steiner_q in q),
/// with boundary 0..n-1: check_compatible_mesh() on it says whether the triangulation covers both
/// polygons with positive triangles.
inline CompatibleMesh pair_mesh(const std::vector<Vec2>& p, const std::vector<Vec2>& q,
                                const std::vector<std::array<int, 3>>& tris,
                                const std::vector<Vec2>& steiner_p = {},
                                const std::vector<Vec2>& steiner_q = {}) {
  std::vector<Vec2> all_p = p, all_q = q;
  all_p.insert(all_p.end(), steiner_p.begin(), steiner_p.end());
  all_q.insert(all_q.end(), steiner_q.begin(), steiner_q.end());
  CompatibleMesh m;
  m.source = matrix(all_p);
  m.target = matrix(all_q);
  m.triangles.resize(static_cast<Eigen::Index>(tris.size()), 3);
  for (std::size_t f = 0; f < tris.size(); ++f)
    for (int k = 0; k < 3; ++k) m.triangles(static_cast<Eigen::Index>(f), k) = tris[f][k];
  for (int i = 0; i < static_cast<int>(p.size()); ++i) m.boundary.push_back(i);
  m.num_input_vertices = static_cast<int>(p.size());
  return m;
}

/// "" when the pair triangulation `t` of p and q (PairTriangulation's local indices) covers both
/// polygons with positive triangles (check_compatible_mesh() on its pair_mesh()), else the problem.
inline std::string pair_problem(const std::vector<Vec2>& p, const std::vector<Vec2>& q,
                                const PairTriangulation& t) {
  if (t.steiner_first.size() != t.steiner_second.size()) return "Steiner lists differ in length";
  return check_compatible_mesh(pair_mesh(p, q, t.triangles, t.steiner_first, t.steiner_second))
      .problem;
}

/// Is q strictly inside the polygon (crossing number; points on the boundary may go either way)?
inline bool inside_polygon(const std::vector<Vec2>& poly, const Vec2& q) {
  bool in = false;
  const std::size_t n = poly.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const Vec2& a = poly[i];
    const Vec2& b = poly[j];
    if ((a.y() > q.y()) != (b.y() > q.y()) &&
        q.x() < (b.x() - a.x()) * (q.y() - a.y()) / (b.y() - a.y()) + a.x()) {
      in = !in;
    }
  }
  return in;
}

/// Do the closed segments a-b and c-d have a point in common (double precision)?
inline bool segments_touch(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  const double d1 = orient2(a, b, c), d2 = orient2(a, b, d), d3 = orient2(c, d, a),
               d4 = orient2(c, d, b);
  if ((d1 > 0 && d2 > 0) || (d1 < 0 && d2 < 0) || (d3 > 0 && d4 > 0) || (d3 < 0 && d4 < 0))
    return false;
  if (d1 != 0 || d2 != 0 || d3 != 0 || d4 != 0) return true;
  // Collinear: the projections onto the line must overlap.
  const Vec2 u = b - a;
  const double s0 = (c - a).dot(u), s1 = (d - a).dot(u);
  return std::max(s0, s1) >= 0 && std::min(s0, s1) <= u.squaredNorm();
}

/// Does the segment a-b lie inside the polygon: it touches no edge of the polygon (closed
/// segments) except the edges at vertex `skip_a` or `skip_b` (the segment's ends, when they are
/// polygon vertices; -1 for none), and its midpoint is inside?
inline bool segment_inside(const std::vector<Vec2>& poly, const Vec2& a, const Vec2& b, int skip_a,
                           int skip_b) {
  const int n = static_cast<int>(poly.size());
  for (int k = 0; k < n; ++k) {
    const int k1 = (k + 1) % n;
    if (k == skip_a || k1 == skip_a || k == skip_b || k1 == skip_b) continue;
    if (segments_touch(a, b, poly[k], poly[k1])) return false;
  }
  return inside_polygon(poly, 0.5 * (a + b));
}

/// One named pair of the corpus.
struct CorpusCase {
  std::string name;
  std::string note;
  Points2 source;
  Points2 target;
};

/// Reads the corpus format described at the top of testdata/polygons/corpus.txt.
/// @throws std::runtime_error naming the file and line on malformed input.
inline std::vector<CorpusCase> read_corpus(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open");
  std::vector<CorpusCase> cases;
  std::string line;
  int line_no = 0;
  auto fail = [&](const std::string& what) {
    throw std::runtime_error(path + ":" + std::to_string(line_no) + ": " + what);
  };
  while (std::getline(in, line)) {
    ++line_no;
    std::istringstream s(line);
    s.imbue(std::locale::classic());
    std::string key;
    if (!(s >> key) || key[0] == '#') continue;
    if (key == "name") {
      cases.emplace_back();
      s >> cases.back().name;
      continue;
    }
    if (cases.empty()) fail("'" + key + "' before the first 'name'");
    if (key == "note") {
      std::getline(s >> std::ws, cases.back().note);
    } else if (key == "source" || key == "target") {
      std::vector<double> xy;
      double v = 0.0;
      while (s >> v) xy.push_back(v);
      if (!s.eof() || xy.size() % 2 != 0) fail("bad coordinate list");
      (key == "source" ? cases.back().source : cases.back().target) = polygon(xy);
    } else {
      fail("unknown key '" + key + "'");
    }
  }
  for (const CorpusCase& c : cases) {
    if (c.source.rows() == 0 || c.source.rows() != c.target.rows()) {
      throw std::runtime_error(path + ": case " + c.name + " has mismatched or empty polygons");
    }
  }
  return cases;
}

/// The pairs of testdata/polygons/corpus.txt.
inline std::vector<CorpusCase> corpus() {
  return read_corpus(std::string(MORPHKIT_TESTDATA_DIR) + "/polygons/corpus.txt");
}

/// The corpus pair called `name`. @throws std::runtime_error if there is none.
inline CorpusCase corpus_case(const std::string& name) {
  for (const CorpusCase& c : corpus())
    if (c.name == name) return c;
  throw std::runtime_error(name + " is not in the corpus");
}

}  // namespace morphkit::test
