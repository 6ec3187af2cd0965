// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/geometry/polygon_with_holes_problem.h"

#include <algorithm>
#include <locale>
#include <sstream>
#include <vector>

#include "core/geometry/closed_segments_intersect.h"
#include "core/geometry/orient2d_sign.h"
#include "core/geometry/polygon_problem.h"

namespace morphkit {
namespace {

std::string fmt(const Vec2& p) {
  std::ostringstream s;
  s.imbue(std::locale::classic());
  s.precision(10);
  s << "(" << p.x() << ", " << p.y() << ")";
  return s.str();
}

Vec2 vertex(const Points2& P, Eigen::Index i) { return Vec2(P(i, 0), P(i, 1)); }

bool boxes_overlap(const Points2& A, const Points2& B) {
  const Eigen::RowVector2d a0 = A.colwise().minCoeff(), a1 = A.colwise().maxCoeff();
  const Eigen::RowVector2d b0 = B.colwise().minCoeff(), b1 = B.colwise().maxCoeff();
  return a0(0) <= b1(0) && b0(0) <= a1(0) && a0(1) <= b1(1) && b0(1) <= a1(1);
}

// The first common point of loops A and B, and whether two edges cross properly there.
struct Contact {
  Vec2 at;
  bool crossing;
};

std::optional<Contact> contact(const Points2& A, const Points2& B) {
  if (!boxes_overlap(A, B)) return std::nullopt;
  std::optional<Contact> touch;
  for (Eigen::Index i = 0; i < A.rows(); ++i) {
    const Vec2 a = vertex(A, i), b = vertex(A, (i + 1) % A.rows());
    for (Eigen::Index j = 0; j < B.rows(); ++j) {
      const Vec2 c = vertex(B, j), d = vertex(B, (j + 1) % B.rows());
      Vec2 at;
      if (!closed_segments_intersect(a, b, c, d, &at)) continue;
      const bool proper = orient2d_sign(a, b, c) * orient2d_sign(a, b, d) < 0 &&
                          orient2d_sign(c, d, a) * orient2d_sign(c, d, b) < 0;
      if (proper) return Contact{at, true};
      if (!touch) touch = Contact{at, false};
    }
  }
  return touch;
}

// Is p strictly inside the simple polygon P? p is known not to lie on P's boundary.
bool inside(const Points2& P, const Vec2& p) {
  bool in = false;
  for (Eigen::Index i = 0, j = P.rows() - 1; i < P.rows(); j = i++) {
    const Vec2 a = vertex(P, j), b = vertex(P, i);
    if ((a.y() > p.y()) == (b.y() > p.y())) continue;
    // Does the edge cross the ray from p to +x? Exact: the sign of orient(lower, upper, p).
    const bool upward = b.y() > a.y();
    const int o = upward ? orient2d_sign(a, b, p) : orient2d_sign(b, a, p);
    if (o > 0) in = !in;
  }
  return in;
}

}  // namespace

std::optional<std::string> polygon_with_holes_problem(const PolygonWithHoles& shape) {
  if (auto problem = polygon_problem(shape.outer)) return "outer loop: " + *problem;
  const std::size_t h = shape.holes.size();
  for (std::size_t k = 0; k < h; ++k) {
    if (auto problem = polygon_problem(shape.holes[k])) {
      return "hole " + std::to_string(k) + ": " + *problem;
    }
  }
  const auto described = [](const Contact& c) {
    return std::string(c.crossing ? " cross" : " touch") + " at " + fmt(c.at);
  };
  for (std::size_t k = 0; k < h; ++k) {
    if (auto c = contact(shape.holes[k], shape.outer)) {
      return "hole " + std::to_string(k) + (c->crossing ? " crosses" : " touches") +
             " the outer loop at " + fmt(c->at);
    }
  }
  for (std::size_t j = 0; j < h; ++j) {
    for (std::size_t k = j + 1; k < h; ++k) {
      if (auto c = contact(shape.holes[j], shape.holes[k])) {
        return "holes " + std::to_string(j) + " and " + std::to_string(k) + described(*c);
      }
    }
  }
  // Without contacts, one vertex decides whether a loop lies inside another.
  for (std::size_t k = 0; k < h; ++k) {
    if (!inside(shape.outer, vertex(shape.holes[k], 0))) {
      return "hole " + std::to_string(k) + " is outside the outer loop";
    }
  }
  for (std::size_t j = 0; j < h; ++j) {
    for (std::size_t k = 0; k < h; ++k) {
      if (j != k && inside(shape.holes[j], vertex(shape.holes[k], 0))) {
        return "hole " + std::to_string(k) + " is inside hole " + std::to_string(j);
      }
    }
  }
  return std::nullopt;
}

}  // namespace morphkit
