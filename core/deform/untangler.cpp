// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/deform/untangler.h"

#include <Eigen/Dense>
#include <Eigen/SparseCholesky>
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>

#include "core/errors.h"
#include "core/geometry/count_inverted_triangles.h"
#include "core/geometry/mean_edge_length.h"
#include "core/geometry/triangle_gradients.h"

namespace morphkit {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

}  // namespace

Untangler::Untangler(Points2 rest_vertices, Triangles triangles)
    : rest_(std::move(rest_vertices)), F_(std::move(triangles)) {
  if (F_.rows() == 0) throw InvalidInput("Untangler: no triangles");
  if (F_.minCoeff() < 0 || F_.maxCoeff() >= rest_.rows()) {
    throw InvalidInput("Untangler: triangle vertex index out of range");
  }
  if (count_inverted_triangles(rest_, F_) > 0) {
    throw InvalidInput("Untangler: a rest triangle is not counter-clockwise");
  }
  const Points2& rest = rest_;
  const Triangles& F = F_;
  const int nv = static_cast<int>(rest.rows());
  const Eigen::Index nf = F.rows();
  ring_.assign(nv, {});
  incident_.assign(nv, {});
  gradient_.resize(nf);
  rest_area_.resize(nf);
  rest_height_.resize(nf);
  for (Eigen::Index f = 0; f < nf; ++f) {
    const Vec2 p0 = rest.row(F(f, 0)), p1 = rest.row(F(f, 1)), p2 = rest.row(F(f, 2));
    gradient_[f] = triangle_gradients(p0, p1, p2);
    const double area2 = orient2(p0, p1, p2);
    rest_area_[f] = 0.5 * area2;
    for (int k = 0; k < 3; ++k) {
      const int v = F(f, k);
      const Vec2 a = rest.row(F(f, (k + 1) % 3)), b = rest.row(F(f, (k + 2) % 3));
      rest_height_[f][k] = area2 / (b - a).norm();
      incident_[v].push_back(static_cast<int>(f));
      for (int d = 1; d < 3; ++d) ring_[v].push_back(F(f, (k + d) % 3));
    }
  }
  local_edge_.assign(nv, mean_edge_length(rest, F));
  for (int v = 0; v < nv; ++v) {
    auto& r = ring_[v];
    std::sort(r.begin(), r.end());
    r.erase(std::unique(r.begin(), r.end()), r.end());
    double shortest = kInf;
    for (int u : r) shortest = std::min(shortest, (rest.row(u) - rest.row(v)).norm());
    if (!r.empty()) local_edge_[v] = shortest;
  }
}

// Untangling move of vertex v with some incident triangle inverted. Within the L-infinity box of
// half-size `box` around `centre`, p* maximises the smallest relative height (height of v over
// the opposite edge / its rest height) of v's incident triangles: a linear program in (x, y, t),
// solved by enumerating its vertices. If that maximum t* is not positive (empty kernel) v goes
// to p*; otherwise to the nearest point where every incident height reaches min(0.2, 0.9 t*)
// (a 2D QP: a projection on one constraint line or the corner of two). Returns true if v moved.
bool Untangler::kernel_move(Points2& V, int v, const Vec2& centre, double box) const {
  constexpr double kGoal = 0.2;
  struct Half {  // t <= a . p + b
    Vec2 a;
    double b;
  };
  std::vector<Half> halves;
  for (int f : incident_[v]) {
    int k = 0;
    while (F_(f, k) != v) ++k;
    const Vec2 a = V.row(F_(f, (k + 1) % 3)), b = V.row(F_(f, (k + 2) % 3));
    const double len = (b - a).norm();
    const double scale = 1.0 / (std::max(len, 1e-12) * rest_height_[f][k]);
    // orient2(p, a, b) = cross(a, b) + p.x (a.y - b.y) + p.y (b.x - a.x)
    halves.push_back({scale * Vec2(a.y() - b.y(), b.x() - a.x()), scale * cross2(a, b)});
  }
  const Vec2 p0 = V.row(v).transpose();
  auto value = [&](const Vec2& p) {
    double t = kInf;
    for (const Half& h : halves) t = std::min(t, h.a.dot(p) + h.b);
    return t;
  };
  const double now = value(p0);
  if (now > 0) return false;
  // Constraints n . (x, y, t) <= c.
  std::vector<std::pair<Eigen::Vector3d, double>> rows;
  for (const Half& h : halves) rows.push_back({Eigen::Vector3d(-h.a.x(), -h.a.y(), 1), h.b});
  rows.push_back({Eigen::Vector3d(1, 0, 0), centre.x() + box});
  rows.push_back({Eigen::Vector3d(-1, 0, 0), -(centre.x() - box)});
  rows.push_back({Eigen::Vector3d(0, 1, 0), centre.y() + box});
  rows.push_back({Eigen::Vector3d(0, -1, 0), -(centre.y() - box)});
  const std::size_t m = rows.size();
  double best_t = -kInf;
  Vec2 best = p0;
  for (std::size_t i = 0; i < m; ++i) {
    for (std::size_t j = i + 1; j < m; ++j) {
      for (std::size_t k = j + 1; k < m; ++k) {
        Eigen::Matrix3d A;
        A.row(0) = rows[i].first.transpose();
        A.row(1) = rows[j].first.transpose();
        A.row(2) = rows[k].first.transpose();
        const double det = A.determinant();
        if (std::abs(det) < 1e-12) continue;
        const Eigen::Vector3d x =
            A.inverse() * Eigen::Vector3d(rows[i].second, rows[j].second, rows[k].second);
        if (!(x.z() > best_t)) continue;
        bool feasible = true;
        for (std::size_t r = 0; r < m && feasible; ++r) {
          feasible = rows[r].first.dot(x) <= rows[r].second + 1e-9 * (1 + std::abs(rows[r].second));
        }
        if (feasible) best_t = x.z(), best = x.head<2>();
      }
    }
  }
  const double top = value(best);
  if (!(top > now)) return false;
  if (!(top > 0)) {  // empty kernel: the least-violating point
    V.row(v) = best.transpose();
    return true;
  }
  // The nearest point of p0 where every incident triangle reaches the goal: p0 projected on
  // one constraint line or the corner of two (a 2D QP, enumerated).
  const double goal = std::min(kGoal, 0.9 * top);
  auto feasible = [&](const Vec2& p) {
    for (const Half& h : halves)
      if (h.a.dot(p) + h.b < goal * (1 - 1e-9)) return false;
    return true;
  };
  Vec2 chosen = best;
  double chosen_d = (best - p0).squaredNorm();
  auto consider = [&](const Vec2& p) {
    const double d = (p - p0).squaredNorm();
    if (d < chosen_d && feasible(p)) chosen = p, chosen_d = d;
  };
  for (std::size_t i = 0; i < halves.size(); ++i) {
    const Half& h = halves[i];
    const double n2 = h.a.squaredNorm();
    if (n2 > 0) consider(p0 + ((goal - h.a.dot(p0) - h.b) / n2) * h.a);
    for (std::size_t j = i + 1; j < halves.size(); ++j) {
      const Half& g = halves[j];
      const double det = cross2(h.a, g.a);
      if (std::abs(det) < 1e-12 * std::sqrt(n2 * g.a.squaredNorm())) continue;
      const double r1 = goal - h.b, r2 = goal - g.b;
      consider(Vec2((r1 * g.a.y() - r2 * h.a.y()) / det, (h.a.x() * r2 - g.a.x() * r1) / det));
    }
  }
  V.row(v) = chosen.transpose();
  return true;
}

bool Untangler::inverted(const Points2& V, Eigen::Index f) const {
  return !(orient2(V.row(F_(f, 0)), V.row(F_(f, 1)), V.row(F_(f, 2))) > 0);
}

UntangleResult Untangler::untangle(Points2& V, const Eigen::VectorXd& fold_angle,
                                   const UntangleOptions& options) const {
  const Triangles& F = F_;
  const int nv = static_cast<int>(rest_.rows());
  const Eigen::Index nf = F.rows();
  if (V.rows() != nv || fold_angle.size() != nf) {
    throw InvalidInput("Untangler: " + std::to_string(V.rows()) + " vertices and " +
                       std::to_string(fold_angle.size()) + " fold angles for a mesh of " +
                       std::to_string(nv) + " and " + std::to_string(nf));
  }
  if (options.rounds < 0 || options.iterations < 0) {
    throw InvalidInput("Untangler: rounds and iterations must be >= 0");
  }
  UntangleResult result;
  std::vector<char> active(nv, 0), seed(nf, 0);
  result.released = active;
  int best_count = count_inverted_triangles(V, F);
  if (best_count == 0 || options.rounds == 0) return result;
  Points2 best = V;
  std::vector<double> weight(nf, 1.0);
  std::vector<int> index(nv, -1);
  for (int round = 1; round <= options.rounds; ++round) {
    result.rounds = round;
    V = best;  // each round starts from the fewest inverted triangles so far
    // Release every vertex within `round` rings of a triangle inverted now or before.
    std::vector<int> front;
    for (Eigen::Index f = 0; f < nf; ++f) {
      if (inverted(V, f)) {
        seed[f] = 1;
        weight[f] *= 8;
      }
    }
    std::vector<int> depth(nv, -1);
    for (Eigen::Index f = 0; f < nf; ++f) {
      if (!seed[f]) continue;
      for (int k = 0; k < 3; ++k) {
        if (depth[F(f, k)] < 0) depth[F(f, k)] = 1, front.push_back(F(f, k));
      }
    }
    for (int d = 1; d < round; ++d) {
      std::vector<int> next;
      for (int v : front)
        for (int u : ring_[v])
          if (depth[u] < 0) depth[u] = d + 1, next.push_back(u);
      front.swap(next);
    }
    std::vector<int> act;
    for (int v = 0; v < nv; ++v) {
      if (depth[v] > 0) active[v] = 1;
      if (active[v]) {
        index[v] = static_cast<int>(act.size());
        act.push_back(v);
      } else {
        index[v] = -1;
      }
    }
    const int n = static_cast<int>(act.size());
    std::vector<int> tris;
    for (Eigen::Index f = 0; f < nf; ++f) {
      if (active[F(f, 0)] || active[F(f, 1)] || active[F(f, 2)])
        tris.push_back(static_cast<int>(f));
    }
    // Weighted per-triangle ARAP on the released region, the rest fixed where it is.
    if (options.iterations > 0) {
      std::vector<Eigen::Triplet<double>> entries;
      Eigen::Matrix<double, Eigen::Dynamic, 2> fixed_rhs =
          Eigen::Matrix<double, Eigen::Dynamic, 2>::Zero(n, 2);
      double trace = 0;
      for (int f : tris) {
        const double c = weight[f] * rest_area_[f];
        for (int k = 0; k < 3; ++k) {
          const int ik = index[F(f, k)];
          if (ik < 0) continue;
          for (int l = 0; l < 3; ++l) {
            const double value = c * gradient_[f].col(k).dot(gradient_[f].col(l));
            const int il = index[F(f, l)];
            if (il >= 0) {
              entries.emplace_back(ik, il, value);
              if (il == ik) trace += value;
            } else {
              fixed_rhs.row(ik) -= value * V.row(F(f, l));
            }
          }
        }
      }
      const double reg = 1e-9 * trace / std::max(n, 1);
      for (int i = 0; i < n; ++i) {
        entries.emplace_back(i, i, reg);
        fixed_rhs.row(i) += reg * V.row(act[i]);
      }
      Eigen::SparseMatrix<double> L(n, n);
      L.setFromTriplets(entries.begin(), entries.end());
      Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> local_solver(L);
      if (local_solver.info() != Eigen::Success)
        throw SolverError("pose deformer: untangling factorisation failed");
      Points2 round_best = V;
      int round_best_count = count_inverted_triangles(V, F);
      Eigen::Matrix<double, Eigen::Dynamic, 2> rhs(n, 2);
      for (int it = 0; it < options.iterations; ++it) {
        rhs = fixed_rhs;
        for (int f : tris) {
          Eigen::Matrix2d J = Eigen::Matrix2d::Zero();
          for (int k = 0; k < 3; ++k)
            J += Vec2(V.row(F(f, k)).transpose()) * gradient_[f].col(k).transpose();
          // A folded triangle's nearest rotation is arbitrary (up to a half turn, which swings a
          // long triangle far): it takes its fold angle instead.
          const double angle = J.determinant() > 0
                                   ? std::atan2(J(1, 0) - J(0, 1), J(0, 0) + J(1, 1))
                                   : fold_angle[f];
          Eigen::Matrix2d R;
          R << std::cos(angle), -std::sin(angle), std::sin(angle), std::cos(angle);
          const double c = weight[f] * rest_area_[f];
          for (int k = 0; k < 3; ++k) {
            const int ik = index[F(f, k)];
            if (ik >= 0) rhs.row(ik) += c * (R * gradient_[f].col(k)).transpose();
          }
        }
        const Eigen::Matrix<double, Eigen::Dynamic, 2> x = local_solver.solve(rhs);
        if (local_solver.info() != Eigen::Success)
          throw SolverError("pose deformer: untangling solve failed");
        for (int i = 0; i < n; ++i) V.row(act[i]) = x.row(i);
        const int count = count_inverted_triangles(V, F);
        if (count < round_best_count) round_best_count = count, round_best = V;
      }
      // Keep ARAP's result only where it reduced the inverted triangles.
      V = round_best;
    }
    // Gauss-Seidel kernel moves of the released vertices with inverted incident triangles.
    // Each vertex stays within a box of 1.5 shortest incident edge lengths around where the sweeps
    // found it, so that it cannot walk away.
    const Points2 start = V;
    for (int sweep = 0; sweep < 30; ++sweep) {
      bool moved = false;
      for (int v : act) {
        bool bad = false;
        for (int f : incident_[v]) bad = bad || inverted(V, f);
        if (bad) moved = kernel_move(V, v, start.row(v).transpose(), 1.5 * local_edge_[v]) || moved;
      }
      if (!moved) break;
    }
    const int count = count_inverted_triangles(V, F);
    if (count < best_count) {
      best_count = count;
      best = V;
      result.released = active;
    }
    if (count == 0) break;
  }
  V = best;
  return result;
}

}  // namespace morphkit
