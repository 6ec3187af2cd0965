// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Header-only helpers for the triangulation tests: polygon transforms, a valid-diagonal
/// predicate, and the reader of testdata/polygons/corpus.txt.
#include <algorithm>
#include <cmath>
#include <fstream>
#include <locale>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/geometry/polygon.h"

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

}  // namespace morphkit::test
