// SPDX-License-Identifier: GPL-3.0-or-later
#include "support/test_polygons.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <vector>

namespace morphkit::test {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Deterministic everywhere: std::mt19937_64's output sequence is fixed by the standard, and the
// conversion to doubles is ours (std::uniform_real_distribution is implementation-defined).
class Rng {
public:
  explicit Rng(std::uint64_t seed, std::uint64_t stream) : engine_(mix(seed) ^ mix(stream + 1)) {}

  /// Uniform in [0, 1), 53 random bits.
  double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  /// Uniform integer in [lo, hi] (the tiny modulo bias is irrelevant here).
  int integer(int lo, int hi) {
    return lo + static_cast<int>(engine_() % static_cast<std::uint64_t>(hi - lo + 1));
  }

private:
  // splitmix64 finaliser: nearby seeds give unrelated engine states.
  static std::uint64_t mix(std::uint64_t z) {
    z += 0x9e3779b97f4a7c15ULL;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
  std::mt19937_64 engine_;
};

void check_n(int n, int minimum) {
  if (n < minimum) throw std::invalid_argument("test polygon needs more vertices");
}

Points2 from_polar(const std::vector<double>& angle, const std::vector<double>& radius) {
  const int n = static_cast<int>(angle.size());
  Points2 P(n, 2);
  for (int i = 0; i < n; ++i) {
    P(i, 0) = radius[i] * std::cos(angle[i]);
    P(i, 1) = radius[i] * std::sin(angle[i]);
  }
  return P;
}

// n sorted angles in [0, 2 pi) with every gap (including the wrap-around) in (min_gap, pi / 2):
// with positive radii the polygon is then simple, star-shaped w.r.t. the origin and
// counter-clockwise. min_gap is 1 % of the mean gap divided by n, so that almost every draw passes.
std::vector<double> sorted_angles(int n, Rng& rng) {
  const double min_gap = 0.01 * 2.0 * kPi / n / n;
  std::vector<double> a(n);
  for (;;) {
    for (double& v : a) v = rng.uniform(0.0, 2.0 * kPi);
    std::sort(a.begin(), a.end());
    bool ok = true;
    for (int i = 0; i < n && ok; ++i) {
      const double gap = i + 1 < n ? a[i + 1] - a[i] : a[0] + 2.0 * kPi - a[i];
      ok = gap > min_gap && gap < 0.5 * kPi;
    }
    if (ok) return a;
  }
}

// Reverses in place if clockwise, keeping row 0 first.
Points2 counter_clockwise(Points2 P) {
  if (signed_area2(P) >= 0.0) return P;
  const Eigen::Index n = P.rows();
  Points2 R(n, 2);
  for (Eigen::Index i = 0; i < n; ++i) R.row(i) = P.row((n - i) % n);
  return R;
}

// Thick Archimedean arm: outer edge r = a + b t + w, inner edge r = a + b t, t in [0, 2 pi turns].
// Neighbouring turns are 2 pi b apart; the arm fills a fraction of that. Returns an empty matrix
// when n vertices cannot draw 1.2 turns without a chord cutting into the neighbouring turn.
Points2 spiral(int n, Rng& rng) {
  const int n_outer = (n + 1) / 2;
  const int n_inner = n - n_outer;
  const double b = 1.0;
  const double pitch = 2.0 * kPi * b;
  const double w = pitch * rng.uniform(0.35, 0.55);
  const double a = pitch * rng.uniform(0.8, 1.5);
  const double gap = pitch - w;
  // The chord between two samples dt apart sags by about r dt^2 / 8; keep it below a third of the
  // smaller clearance (arm width, gap) at the outermost radius by capping the number of turns.
  double turns = rng.uniform(1.2, 2.5);
  for (;; turns -= 0.02) {
    if (turns < 1.2) return {};
    const double t_max = 2.0 * kPi * turns;
    const double dt = t_max / (n_inner - 1);
    const double r_max = a + b * t_max + w;
    if (r_max * dt * dt / 8.0 < std::min(w, gap) / 3.0) break;
  }
  const double t_max = 2.0 * kPi * turns;
  const double phase = rng.uniform(0.0, 2.0 * kPi);
  const double handed = rng.uniform() < 0.5 ? 1.0 : -1.0;
  Points2 P(n, 2);
  auto put = [&](int row, double t, double r) {
    P(row, 0) = r * std::cos(handed * t + phase);
    P(row, 1) = r * std::sin(handed * t + phase);
  };
  for (int i = 0; i < n_outer; ++i) {
    const double t = t_max * i / (n_outer - 1);
    put(i, t, a + b * t + w);
  }
  for (int i = 0; i < n_inner; ++i) {
    const double t = t_max * (n_inner - 1 - i) / (n_inner - 1);
    put(n_outer + i, t, a + b * t);
  }
  return counter_clockwise(P);
}

// A bar [0, width] x [0, 1] with k teeth of random widths and lengths on top; vertices left over
// go on the bottom edge, bent into a shallow arc so that no three consecutive vertices are
// collinear.
Points2 comb(int n, Rng& rng) {
  const int max_teeth = (n - 4) / 4;
  const int k = rng.integer(std::max(1, max_teeth / 2), max_teeth);
  const int bottom = n - 4 - 4 * k;  // extra vertices on the bottom edge
  const double width = 2.0 * k + 1.0;
  std::vector<double> x0(k);
  std::vector<double> x1(k);
  std::vector<double> len(k);
  for (int i = 0; i < k; ++i) {
    const double half = rng.uniform(0.15, 0.45);
    const double centre = 2.0 * i + 1.5 + rng.uniform(-0.5 + half, 0.5 - half) * 0.9;
    x0[i] = centre - half;
    x1[i] = centre + half;
    len[i] = rng.uniform(1.0, 8.0);
  }
  const double sag = 0.3;
  Points2 P(n, 2);
  int row = 0;
  auto put = [&](double x, double y) {
    P(row, 0) = x;
    P(row, 1) = y;
    ++row;
  };
  put(0.0, 0.0);
  for (int i = 1; i <= bottom; ++i) {
    const double x = width * i / (bottom + 1);
    put(x, -sag * std::sin(kPi * x / width));
  }
  put(width, 0.0);
  put(width, 1.0);
  for (int i = k - 1; i >= 0; --i) {
    put(x1[i], 1.0);
    put(x1[i], 1.0 + len[i]);
    put(x0[i], 1.0 + len[i]);
    put(x0[i], 1.0);
  }
  put(0.0, 1.0);
  return P;
}

}  // namespace

Points2 random_star(int n, std::uint64_t seed) {
  check_n(n, 5);
  Rng rng(seed, 1);
  const std::vector<double> angle = sorted_angles(n, rng);
  std::vector<double> radius(n);
  for (double& r : radius) r = rng.uniform(0.2, 1.0);
  return from_polar(angle, radius);
}

Points2 random_spiky(int n, std::uint64_t seed) {
  check_n(n, 5);
  Rng rng(seed, 2);
  // Stratified angles keep the alternation even: spike, notch, spike, ...
  std::vector<double> angle(n);
  std::vector<double> radius(n);
  const double phase = rng.uniform(0.0, 2.0 * kPi);
  for (int i = 0; i < n; ++i) {
    angle[i] = phase + 2.0 * kPi * (i + rng.uniform(0.1, 0.9)) / n;
    radius[i] = i % 2 == 0 ? rng.uniform(0.6, 1.0) : rng.uniform(0.03, 0.25);
  }
  return from_polar(angle, radius);
}

Points2 random_spiral_or_comb(int n, std::uint64_t seed) {
  check_n(n, 8);
  Rng rng(seed, 3);
  if (rng.uniform() < 0.5) {
    Points2 P = spiral(n, rng);
    if (P.rows() == n) return P;
  }
  return comb(n, rng);
}

Points2 random_polygon(int n, std::uint64_t seed) {
  switch (seed % 3) {
    case 0:
      return random_star(n, seed / 3);
    case 1:
      return random_spiky(n, seed / 3);
    default:
      return random_spiral_or_comb(n, seed / 3);
  }
}

double distance_to_boundary(const Points2& P, const Eigen::RowVector2d& q) {
  double best = std::numeric_limits<double>::max();
  for (Eigen::Index i = 0; i < P.rows(); ++i) {
    const Eigen::RowVector2d a = P.row(i);
    const Eigen::RowVector2d b = P.row((i + 1) % P.rows());
    const double t = std::clamp((q - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
    best = std::min(best, (q - (a + t * (b - a))).norm());
  }
  return best;
}

}  // namespace morphkit::test
