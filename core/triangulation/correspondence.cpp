// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/triangulation/correspondence.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "core/errors.h"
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
  validate_polygon(P, "source");
  validate_polygon(Q, "target");
  Correspondence out;
  out.method = "automatic";
  out.target_reversed = orientation(P) != orientation(Q);
  const Points2 Qw = out.target_reversed ? reversed_keep_first(Q) : Q;

  Points2 ps(n, 2);
  Points2 qs(n, 2);
  sample_span(P, 0, 0, n, ps, 0);
  sample_span(Qw, 0, 0, n, qs, 0);

  auto normalised = [n](const Points2& X) {
    const Eigen::RowVector2d c = X.colwise().mean();
    Points2 Y = X.rowwise() - c;
    const double rms = std::sqrt(Y.squaredNorm() / n);
    return Points2(Y / rms);
  };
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

}  // namespace morphkit
