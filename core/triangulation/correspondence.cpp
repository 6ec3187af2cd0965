// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/triangulation/correspondence.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>

#include "core/errors.h"
#include "core/geometry/pi.h"
#include "core/geometry/validate_polygon.h"

namespace morphkit {
namespace {

using std::to_string;

int orientation(const Points2& P) { return signed_area2(P) > 0.0 ? 1 : -1; }

// Q traversed the other way round, vertex 0 kept first: row i is Q's row (m - i) mod m.
Points2 reversed_keep_first(const Points2& Q) {
  const Eigen::Index m = Q.rows();
  Points2 R(m, 2);
  for (Eigen::Index i = 0; i < m; ++i) R.row(i) = Q.row((m - i) % m);
  return R;
}

int wrap(int i, int m) { return ((i % m) + m) % m; }

// Length of P's boundary from vertex a forward to vertex b (the whole loop when a == b).
double span_length(const Points2& P, int a, int b) {
  const int m = static_cast<int>(P.rows());
  const int edges = a == b ? m : wrap(b - a, m);
  double length = 0.0;
  for (int k = 0; k < edges; ++k) {
    length += (P.row((a + k + 1) % m) - P.row((a + k) % m)).norm();
  }
  return length;
}

// Writes `count` points of the span of P from vertex a forward to vertex b (whole loop if a == b)
// into rows row..row+count-1 of out, at arc lengths j L / count: the first is vertex a exactly,
// all lie on P's boundary and are distinct (strictly increasing arc length).
void sample_span(const Points2& P, int a, int b, int count, Points2& out, int row) {
  const int m = static_cast<int>(P.rows());
  const int edges = a == b ? m : wrap(b - a, m);
  std::vector<double> cum(edges + 1, 0.0);
  for (int k = 0; k < edges; ++k) {
    cum[k + 1] = cum[k] + (P.row((a + k + 1) % m) - P.row((a + k) % m)).norm();
  }
  const double length = cum[edges];
  int e = 0;
  for (int j = 0; j < count; ++j) {
    const double s = length * static_cast<double>(j) / static_cast<double>(count);
    while (e + 1 < edges && cum[e + 1] <= s) ++e;
    const double len = cum[e + 1] - cum[e];
    const double t = std::clamp((s - cum[e]) / len, 0.0, 1.0);
    const auto p0 = P.row((a + e) % m);
    const auto p1 = P.row((a + e + 1) % m);
    out.row(row + j) = t == 0.0 ? Eigen::RowVector2d(p0) : Eigen::RowVector2d(p0 + t * (p1 - p0));
  }
}

// Splits n points over spans with the given relative weights (summing to 1): each span gets at
// least one point (its anchor), the rest follows the weights by largest remainder, ties to the
// lower span index.
std::vector<int> allocate_points(const std::vector<double>& weights, int n) {
  const int k = static_cast<int>(weights.size());
  std::vector<int> counts(k);
  std::vector<double> ideal(k);
  int total = 0;
  for (int i = 0; i < k; ++i) {
    ideal[i] = weights[i] * n;
    counts[i] = std::max(1, static_cast<int>(std::floor(ideal[i])));
    total += counts[i];
  }
  while (total < n) {
    int best = 0;
    for (int i = 1; i < k; ++i) {
      if (ideal[i] - counts[i] > ideal[best] - counts[best]) best = i;
    }
    ++counts[best];
    ++total;
  }
  while (total > n) {
    int best = -1;
    for (int i = 0; i < k; ++i) {
      if (counts[i] > 1 && (best < 0 || ideal[i] - counts[i] < ideal[best] - counts[best])) {
        best = i;
      }
    }
    --counts[best];
    --total;
  }
  return counts;
}

// Resampling cuts corners; with too few points a chord can cross another part of the boundary.
void check_resampled(const Points2& R, const std::string& which, int n) {
  try {
    validate_polygon(R, "resampled " + which);
  } catch (const InvalidInput& e) {
    throw InvalidInput(std::string(e.what()) + " (" + to_string(n) +
                       " points are too few for this shape; use more)");
  }
}

void check_anchor_order(const std::vector<int>& idx, int m, const std::string& which) {
  int previous = 0;
  for (std::size_t k = 1; k < idx.size(); ++k) {
    const int offset = wrap(idx[k] - idx[0], m);
    if (offset <= previous) {
      throw InvalidInput("anchors " + to_string(k - 1) + " and " + to_string(k) + " (" + which +
                         " vertices " + to_string(idx[k - 1]) + " and " + to_string(idx[k]) +
                         ") are not in strictly increasing cyclic order along the " + which);
    }
    previous = offset;
  }
}

// X moved and scaled to centroid 0 and RMS radius 1.
Points2 normalised(const Points2& X) {
  const Eigen::RowVector2d c = X.colwise().mean();
  Points2 Y = X.rowwise() - c;
  return Y / std::sqrt(Y.squaredNorm() / static_cast<double>(X.rows()));
}

// Both polygons validated, Q in P's orientation (reversed keeping vertex 0 where they differ), and
// both sampled at m equal arc-length steps from vertex 0.
struct Sampled {
  bool target_reversed = false;
  Points2 oriented_target;  // Q, in P's orientation
  Points2 source, target;   // m samples of P and of oriented_target
};

Sampled sample_both(const Points2& P, const Points2& Q, int m) {
  validate_polygon(P, "source");
  validate_polygon(Q, "target");
  Sampled s;
  s.target_reversed = orientation(P) != orientation(Q);
  s.oriented_target = s.target_reversed ? reversed_keep_first(Q) : Q;
  s.source.resize(m, 2);
  s.target.resize(m, 2);
  sample_span(P, 0, 0, m, s.source, 0);
  sample_span(s.oriented_target, 0, 0, m, s.target, 0);
  return s;
}

constexpr double kInf = std::numeric_limits<double>::infinity();

// Per-sample features of a densely and uniformly sampled closed boundary X (M by 2).
struct Features {
  Points2 position;             // normalised: centroid 0, RMS radius 1
  std::vector<double> tangent;  // direction of X[k+1] - X[k-1], radians
  std::vector<double> turning;  // signed turn from X[k-w]->X[k] to X[k]->X[k+w], divided by pi
};

Features features(const Points2& X) {
  const int m = static_cast<int>(X.rows());
  Features f;
  f.position = normalised(X);
  const int w = std::max(1, m / 50);
  f.tangent.resize(m);
  f.turning.resize(m);
  for (int k = 0; k < m; ++k) {
    const Eigen::RowVector2d d = X.row((k + 1) % m) - X.row((k + m - 1) % m);
    f.tangent[k] = std::atan2(d.y(), d.x());
    const Eigen::RowVector2d a = X.row(k) - X.row((k + m - w) % m);
    const Eigen::RowVector2d b = X.row((k + w) % m) - X.row(k);
    f.turning[k] = std::atan2(a.x() * b.y() - a.y() * b.x(), a.dot(b)) / kPi;
  }
  return f;
}

// The alignment of source samples 0..m with target samples s..s+m (cyclic), as DTW over the cost
// matrix C (m by m, C(i, j) for source i and target j). Returns the total cost; when `path` is
// given, also the nodes (i, j - s) from (0, 0) up to but excluding (m, m).
double align(const Eigen::MatrixXd& C, int s, double penalty,
             std::vector<std::pair<int, int>>* path) {
  const int m = static_cast<int>(C.rows());
  const int w = m + 1;
  std::vector<double> D(static_cast<std::size_t>(w) * w, kInf);
  std::vector<std::uint8_t> step(path != nullptr ? D.size() : 0, 0);
  D[0] = 0.0;
  static constexpr int kDi[3] = {1, 1, 2};
  static constexpr int kDj[3] = {1, 2, 1};
  for (int i = 1; i <= m; ++i) {
    for (int j = 1; j <= m; ++j) {
      const double c = C(i % m, (j + s) % m);
      double best = kInf;
      int which = 0;
      for (int k = 0; k < 3; ++k) {
        const int pi = i - kDi[k];
        const int pj = j - kDj[k];
        if (pi < 0 || pj < 0) continue;
        const double prev = D[static_cast<std::size_t>(pi) * w + pj];
        const double v = prev + 0.5 * (kDi[k] + kDj[k]) * c + (k == 0 ? 0.0 : penalty);
        if (v < best) {
          best = v;
          which = k;
        }
      }
      D[static_cast<std::size_t>(i) * w + j] = best;
      if (path != nullptr)
        step[static_cast<std::size_t>(i) * w + j] = static_cast<std::uint8_t>(which);
    }
  }
  if (path != nullptr) {
    path->clear();
    int i = m;
    int j = m;
    while (i > 0 || j > 0) {
      const int k = step[static_cast<std::size_t>(i) * w + j];
      i -= kDi[k];
      j -= kDj[k];
      path->emplace_back(i, j);
    }
    std::reverse(path->begin(), path->end());
  }
  return D.back();
}

// The points of P's boundary at the arc lengths s (from vertex 0, each in [0, length of P)).
Points2 points_at_arc_lengths(const Points2& P, const std::vector<double>& s) {
  const int m = static_cast<int>(P.rows());
  std::vector<double> cum(m + 1, 0.0);
  for (int k = 0; k < m; ++k) cum[k + 1] = cum[k] + (P.row((k + 1) % m) - P.row(k)).norm();
  Points2 out(static_cast<Eigen::Index>(s.size()), 2);
  for (std::size_t r = 0; r < s.size(); ++r) {
    const int e = std::clamp(
        static_cast<int>(std::upper_bound(cum.begin(), cum.end(), s[r]) - cum.begin()) - 1, 0,
        m - 1);
    const double t = std::clamp((s[r] - cum[e]) / (cum[e + 1] - cum[e]), 0.0, 1.0);
    const auto p0 = P.row(e);
    const auto p1 = P.row((e + 1) % m);
    out.row(static_cast<Eigen::Index>(r)) =
        t == 0.0 ? Eigen::RowVector2d(p0) : Eigen::RowVector2d(p0 + t * (p1 - p0));
  }
  return out;
}

}  // namespace

Correspondence resample_with_anchors(const Points2& P, const Points2& Q,
                                     const std::vector<AnchorPair>& anchors, int n) {
  const int k = static_cast<int>(anchors.size());
  if (k == 0) throw InvalidInput("anchors: at least one anchor pair is needed");
  if (n < std::max(3, k)) {
    throw InvalidInput("resampling to " + to_string(n) + " points: need at least " +
                       to_string(std::max(3, k)) + " (3 and one per anchor)");
  }
  validate_polygon(P, "source");
  validate_polygon(Q, "target");
  const int mp = static_cast<int>(P.rows());
  const int mq = static_cast<int>(Q.rows());
  for (int i = 0; i < k; ++i) {
    if (anchors[i].source < 0 || anchors[i].source >= mp) {
      throw InvalidInput("anchor " + to_string(i) + ": source index " +
                         to_string(anchors[i].source) + " out of range [0, " + to_string(mp) + ")");
    }
    if (anchors[i].target < 0 || anchors[i].target >= mq) {
      throw InvalidInput("anchor " + to_string(i) + ": target index " +
                         to_string(anchors[i].target) + " out of range [0, " + to_string(mq) + ")");
    }
  }

  Correspondence out;
  out.method = "anchors";
  out.target_reversed = orientation(P) != orientation(Q);
  const Points2 Qw = out.target_reversed ? reversed_keep_first(Q) : Q;
  std::vector<int> ap(k);
  std::vector<int> aq(k);
  for (int i = 0; i < k; ++i) {
    ap[i] = anchors[i].source;
    aq[i] = out.target_reversed ? wrap(-anchors[i].target, mq) : anchors[i].target;
  }
  check_anchor_order(ap, mp, "source");
  check_anchor_order(aq, mq,
                     out.target_reversed ? "target (reversed to match the source)" : "target");

  const double lp = span_length(P, 0, 0);
  const double lq = span_length(Qw, 0, 0);
  std::vector<double> weights(k);
  for (int i = 0; i < k; ++i) {
    const int j = (i + 1) % k;
    weights[i] =
        k == 1 ? 1.0
               : 0.5 * (span_length(P, ap[i], ap[j]) / lp + span_length(Qw, aq[i], aq[j]) / lq);
  }
  const std::vector<int> counts = allocate_points(weights, n);
  out.source.resize(n, 2);
  out.target.resize(n, 2);
  int row = 0;
  for (int i = 0; i < k; ++i) {
    const int j = (i + 1) % k;
    sample_span(P, ap[i], ap[j], counts[i], out.source, row);
    sample_span(Qw, aq[i], aq[j], counts[i], out.target, row);
    row += counts[i];
  }
  check_resampled(out.source, "source", n);
  check_resampled(out.target, "target", n);
  return out;
}

Correspondence automatic_correspondence(const Points2& P, const Points2& Q, int n) {
  if (n < 3) throw InvalidInput("resampling to " + to_string(n) + " points: need at least 3");
  const Sampled sampled = sample_both(P, Q, n);
  const Points2& ps = sampled.source;
  const Points2& qs = sampled.target;
  Correspondence out;
  out.method = "automatic";
  out.target_reversed = sampled.target_reversed;
  const Points2 pn = normalised(ps);
  const Points2 qn = normalised(qs);

  int best_shift = 0;
  double best_sum = std::numeric_limits<double>::max();
  for (int s = 0; s < n; ++s) {
    double sum = 0.0;
    for (int i = 0; i < n && sum < best_sum; ++i) {
      sum += (pn.row(i) - qn.row((i + s) % n)).squaredNorm();
    }
    if (sum < best_sum) {
      best_sum = sum;
      best_shift = s;
    }
  }
  const double best_cost = best_sum / n;

  out.source = ps;
  out.target.resize(n, 2);
  for (int i = 0; i < n; ++i) out.target.row(i) = qs.row((i + best_shift) % n);
  out.target_shift = best_shift;
  out.cost = best_cost;
  check_resampled(out.source, "source", n);
  check_resampled(out.target, "target", n);
  return out;
}

Correspondence feature_correspondence(const Points2& P, const Points2& Q, int n,
                                      const FeatureCorrespondenceOptions& options) {
  if (n < 3) throw InvalidInput("resampling to " + to_string(n) + " points: need at least 3");
  if (!(options.tangent_weight >= 0.0) || !(options.turning_weight >= 0.0) ||
      !(options.stretch_penalty >= 0.0)) {
    throw InvalidInput("feature correspondence: weights must be >= 0");
  }
  const int m = options.samples > 0 ? options.samples : std::clamp(8 * n, 512, 1024);
  const Sampled sampled = sample_both(P, Q, m);
  const Points2& Qw = sampled.oriented_target;
  Correspondence out;
  out.method = "features";
  out.target_reversed = sampled.target_reversed;

  const Features fp = features(sampled.source);
  const Features fq = features(sampled.target);
  Eigen::MatrixXd C(m, m);
  for (int i = 0; i < m; ++i) {
    for (int j = 0; j < m; ++j) {
      const double dt = fp.turning[i] - fq.turning[j];
      C(i, j) = (fp.position.row(i) - fq.position.row(j)).squaredNorm() +
                options.tangent_weight * (1.0 - std::cos(fp.tangent[i] - fq.tangent[j])) +
                options.turning_weight * dt * dt;
    }
  }

  // Every stride-th cyclic start, then every start around the best of those.
  const int stride = std::max(1, m / 64);
  int best_s = 0;
  double best = kInf;
  auto try_start = [&](int s) {
    const double v = align(C, s, options.stretch_penalty, nullptr);
    if (v < best) {
      best = v;
      best_s = s;
    }
  };
  for (int s = 0; s < m; s += stride) try_start(s);
  const int coarse = best_s;
  for (int d = 1; d < stride; ++d) {
    try_start((coarse + d) % m);
    try_start((coarse - d + m) % m);
  }
  std::vector<std::pair<int, int>> path;
  align(C, best_s, options.stretch_penalty, &path);

  // The alignment as a piecewise-linear map between arc-length parameters, read at n equal steps
  // of the parameter i + j.
  path.emplace_back(m, m);
  const double lp = span_length(P, 0, 0);
  const double lq = span_length(Qw, 0, 0);
  std::vector<double> sp(n);
  std::vector<double> sq(n);
  std::size_t k = 0;
  for (int r = 0; r < n; ++r) {
    const double u = 2.0 * m * r / n;
    while (path[k + 1].first + path[k + 1].second <= u) ++k;
    const auto [i0, j0] = path[k];
    const auto [i1, j1] = path[k + 1];
    const double t = (u - (i0 + j0)) / ((i1 + j1) - (i0 + j0));
    const double i = i0 + t * (i1 - i0);
    const double j = std::fmod(j0 + t * (j1 - j0) + best_s, static_cast<double>(m));
    sp[r] = r == 0 ? 0.0 : lp * i / m;
    sq[r] = lq * j / m;
  }
  out.source = points_at_arc_lengths(P, sp);
  out.target = points_at_arc_lengths(Qw, sq);
  out.cost = best / m;
  check_resampled(out.source, "source", n);
  check_resampled(out.target, "target", n);
  return out;
}

}  // namespace morphkit
