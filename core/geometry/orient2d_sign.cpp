// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/geometry/orient2d_sign.h"

#include <cmath>
#include <vector>

namespace morphkit {
namespace {

// Error-free product: a * b == hi + lo exactly (barring underflow).
void two_product(double a, double b, double& hi, double& lo) {
  hi = a * b;
  lo = std::fma(a, b, -hi);
}

// Shewchuk's Grow-Expansion with zero elimination: e (non-overlapping, increasing magnitude) += b.
void grow_expansion(std::vector<double>& e, double b) {
  std::vector<double> out;
  out.reserve(e.size() + 1);
  double q = b;
  for (double ei : e) {
    const double sum = q + ei;
    const double bv = sum - q;
    const double err = (q - (sum - bv)) + (ei - bv);
    if (err != 0.0) out.push_back(err);
    q = sum;
  }
  if (q != 0.0) out.push_back(q);
  e.swap(out);
}

// Exact sign of the orientation determinant, by expansion arithmetic on its six products.
int orient_exact(const Vec2& a, const Vec2& b, const Vec2& c) {
  const double terms[6][2] = {{b.x(), c.y()},  {-b.x(), a.y()}, {-a.x(), c.y()},
                              {-b.y(), c.x()}, {b.y(), a.x()},  {a.y(), c.x()}};
  std::vector<double> e;
  e.reserve(12);
  for (const auto& t : terms) {
    double hi = 0.0;
    double lo = 0.0;
    two_product(t[0], t[1], hi, lo);
    grow_expansion(e, lo);
    grow_expansion(e, hi);
  }
  if (e.empty()) return 0;
  return e.back() > 0.0 ? 1 : -1;
}

int sign(double v) { return (v > 0.0) - (v < 0.0); }

}  // namespace

int orient2d_sign(const Vec2& a, const Vec2& b, const Vec2& c) {
  const double detleft = (a.x() - c.x()) * (b.y() - c.y());
  const double detright = (a.y() - c.y()) * (b.x() - c.x());
  const double det = detleft - detright;
  double detsum = 0.0;
  if (detleft > 0.0) {
    if (detright <= 0.0) return sign(det);
    detsum = detleft + detright;
  } else if (detleft < 0.0) {
    if (detright >= 0.0) return sign(det);
    detsum = -detleft - detright;
  } else {
    return sign(det);
  }
  constexpr double kEps = 1.1102230246251565e-16;  // 2^-53
  constexpr double kErrBound = (3.0 + 16.0 * kEps) * kEps;
  const double bound = kErrBound * detsum;
  if (det >= bound || -det >= bound) return sign(det);
  return orient_exact(a, b, c);
}

}  // namespace morphkit
