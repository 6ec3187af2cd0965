// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Helpers for tests/core/render: synthetic textures, jittered grid meshes, PSNR and the
/// "pixel square inside the union of triangles" predicate of the crack tests.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <map>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "core/geometry/polygon.h"
#include "core/render/rgba_image.h"

namespace Catch {
template <>
struct StringMaker<morphkit::Rgba8> {
  static std::string convert(const morphkit::Rgba8& c) {
    return "rgba(" + std::to_string(c.r) + "," + std::to_string(c.g) + "," + std::to_string(c.b) +
           "," + std::to_string(c.a) + ")";
  }
};
}  // namespace Catch

namespace morphkit::test {

/// An opaque texture with detail at several scales (sinusoids plus seeded noise), so that a
/// wrong sample position shows.
inline RgbaImage detailed_texture(int w, int h, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> noise(-20, 20);
  RgbaImage img(w, h);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const auto ch = [&](double fx, double fy, double phase) {
        const double v = 128 + 80 * std::sin(fx * x + phase) * std::cos(fy * y) + noise(rng);
        return static_cast<std::uint8_t>(std::clamp(v, 0.0, 255.0));
      };
      img.set(x, y, {ch(0.21, 0.13, 0), ch(0.07, 0.31, 1), ch(0.43, 0.05, 2), 255});
    }
  }
  return img;
}

/// An opaque texture that varies slowly (a linear ramp per channel): neighbours differ little.
inline RgbaImage smooth_texture(int w, int h) {
  RgbaImage img(w, h);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      img.set(
          x, y,
          {static_cast<std::uint8_t>(40 + 150 * x / w), static_cast<std::uint8_t>(40 + 150 * y / h),
           static_cast<std::uint8_t>(200 - 100 * (x + y) / (w + h)), 255});
    }
  }
  return img;
}

/// An n by n grid of squares, each split in two, over [x0, x0 + size]^2, interior vertices moved
/// by up to `jitter` of a cell (seeded): many triangles sharing edges and vertices.
inline std::pair<Points2, Triangles> jittered_grid(int n, double x0, double size, double jitter,
                                                   unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-jitter, jitter);
  Points2 V((n + 1) * (n + 1), 2);
  const double cell = size / n;
  for (int j = 0; j <= n; ++j) {
    for (int i = 0; i <= n; ++i) {
      const bool inner = i > 0 && i < n && j > 0 && j < n;
      V.row(i + (n + 1) * j) << x0 + cell * (i + (inner ? u(rng) : 0)),
          x0 + cell * (j + (inner ? u(rng) : 0));
    }
  }
  Triangles F(2 * n * n, 3);
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      const int v = i + (n + 1) * j, q = 2 * (i + n * j);
      const bool flip = (i + j) % 2;  // both diagonals, so vertices of degree 4 and 8
      if (flip)
        F.row(q) << v, v + 1, v + n + 1, F.row(q + 1) << v + 1, v + n + 2, v + n + 1;
      else
        F.row(q) << v, v + 1, v + n + 2, F.row(q + 1) << v, v + n + 2, v + n + 1;
    }
  }
  return {V, F};
}

/// Peak signal-to-noise ratio in dB of the RGB channels of a and b over the pixels where
/// `use(x, y)`; infinity when they are equal there.
template <class Use>
double psnr(const RgbaImage& a, const RgbaImage& b, Use&& use) {
  double sum = 0;
  long count = 0;
  for (int y = 0; y < a.height; ++y) {
    for (int x = 0; x < a.width; ++x) {
      if (!use(x, y)) continue;
      const Rgba8 p = a.at(x, y), q = b.at(x, y);
      const double d[3] = {1.0 * p.r - q.r, 1.0 * p.g - q.g, 1.0 * p.b - q.b};
      sum += d[0] * d[0] + d[1] * d[1] + d[2] * d[2], count += 3;
    }
  }
  if (count == 0) return 0;
  const double mse = sum / count;
  return mse == 0 ? INFINITY : 10 * std::log10(255.0 * 255.0 / mse);
}

/// Decides for picture points (pixel units) whether the whole pixel square around a centre lies
/// inside the union of the triangles: the centre is inside one (strictly) and farther than
/// `margin` (default 0.75 > sqrt(2) / 2) from every boundary edge (used by one triangle).
class UnionInterior {
public:
  UnionInterior(const Points2& P, const Triangles& F, double margin = 0.75)
      : P_(P), F_(F), margin_(margin) {
    std::map<std::pair<int, int>, int> uses;
    for (Eigen::Index f = 0; f < F.rows(); ++f) {
      for (int k = 0; k < 3; ++k) {
        const int a = F(f, k), b = F(f, (k + 1) % 3);
        ++uses[{std::min(a, b), std::max(a, b)}];
      }
    }
    for (const auto& [e, n] : uses) {
      if (n == 1) boundary_.push_back(e);
    }
  }
  bool operator()(double x, double y) const {
    for (const auto& [a, b] : boundary_) {
      const double ax = P_(a, 0), ay = P_(a, 1), dx = P_(b, 0) - ax, dy = P_(b, 1) - ay;
      const double s = std::clamp(((x - ax) * dx + (y - ay) * dy) / (dx * dx + dy * dy), 0.0, 1.0);
      if (std::hypot(x - ax - s * dx, y - ay - s * dy) <= margin_) return false;
    }
    for (Eigen::Index f = 0; f < F_.rows(); ++f) {
      double o[3];
      for (int k = 0; k < 3; ++k) {
        const int a = F_(f, k), b = F_(f, (k + 1) % 3);
        o[k] = (P_(b, 0) - P_(a, 0)) * (y - P_(a, 1)) - (P_(b, 1) - P_(a, 1)) * (x - P_(a, 0));
      }
      if ((o[0] > 0 && o[1] > 0 && o[2] > 0) || (o[0] < 0 && o[1] < 0 && o[2] < 0)) return true;
    }
    return false;
  }

private:
  const Points2& P_;
  const Triangles& F_;
  double margin_;
  std::vector<std::pair<int, int>> boundary_;
};

}  // namespace morphkit::test
