// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/refinement/polish_angles.h"

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "core/errors.h"
#include "core/geometry/pi.h"

namespace morphkit {
namespace {

constexpr double kRadians = kPi / 180.0;

// The unknowns of one vertex: its first index (-1: fixed) and either two (x, y) or one (the
// distance along `axis`, a unit vector).
struct Unknown {
  int first = -1;
  Vec2 axis = Vec2::Zero();  // zero: both coordinates
};

// Residuals max(0, goal - angle) of every corner and, when J is given, their gradients as
// the normal equations J^T J (triplets) and J^T r, over the unknowns.
double residuals(const std::vector<std::array<int, 3>>& tris, const std::vector<Vec2>& P,
                 const std::vector<Unknown>& unknown, double goal,
                 std::vector<Eigen::Triplet<double>>* JtJ, Eigen::VectorXd* Jtr) {
  double energy = 0.0;
  for (const auto& tri : tris) {
    for (int k = 0; k < 3; ++k) {
      const int a = tri[k], b = tri[(k + 1) % 3], c = tri[(k + 2) % 3];
      const Vec2 u = P[b] - P[a], v = P[c] - P[a];
      const double theta = std::atan2(cross2(u, v), u.dot(v));
      if (theta >= goal) continue;
      const double r = goal - theta;
      energy += r * r;
      if (JtJ == nullptr) continue;
      // d theta / d c = perp(v) / |v|^2, d theta / d b = -perp(u) / |u|^2, d a = -(d b + d c);
      // the residual's gradient is minus these.
      const Vec2 gc = -Vec2(-v.y(), v.x()) / v.squaredNorm();
      const Vec2 gb = Vec2(-u.y(), u.x()) / u.squaredNorm();
      const Vec2 ga = -(gb + gc);
      const Unknown* ids[3] = {&unknown[a], &unknown[b], &unknown[c]};
      const Vec2* grads[3] = {&ga, &gb, &gc};
      // Each vertex's gradient over its own unknowns (one or two of them).
      double g[3][2];
      int dims[3];
      for (int i = 0; i < 3; ++i) {
        const bool sliding = ids[i]->axis != Vec2::Zero();
        dims[i] = ids[i]->first < 0 ? 0 : sliding ? 1 : 2;
        g[i][0] = sliding ? grads[i]->dot(ids[i]->axis) : (*grads[i])(0);
        g[i][1] = (*grads[i])(1);
      }
      for (int i = 0; i < 3; ++i) {
        for (int di = 0; di < dims[i]; ++di) {
          const int row = ids[i]->first + di;
          (*Jtr)(row) += g[i][di] * r;
          for (int j = 0; j < 3; ++j)
            for (int dj = 0; dj < dims[j]; ++dj)
              JtJ->emplace_back(row, ids[j]->first + dj, g[i][di] * g[j][dj]);
        }
      }
    }
  }
  return energy;
}

}  // namespace

std::vector<Vec2> polish_angles(const std::vector<std::array<int, 3>>& tris,
                                const std::vector<Vec2>& pos, const std::vector<bool>& movable,
                                double goal_deg, int iterations, const std::vector<Vec2>& slide) {
  if (movable.size() != pos.size())
    throw InvalidInput("polish_angles: " + std::to_string(movable.size()) + " movable flags for " +
                       std::to_string(pos.size()) + " vertices");
  if (!slide.empty() && slide.size() != pos.size())
    throw InvalidInput("polish_angles: " + std::to_string(slide.size()) + " slide directions for " +
                       std::to_string(pos.size()) + " vertices");
  if (!(goal_deg > 0.0 && goal_deg < 60.0))
    throw InvalidInput("polish_angles: the goal must be in (0, 60) degrees");
  const int nv = static_cast<int>(pos.size());
  for (const auto& tri : tris)
    for (const int v : tri)
      if (v < 0 || v >= nv) throw InvalidInput("polish_angles: vertex index out of range");
  std::vector<Unknown> unknown(pos.size());
  int n = 0;
  for (int v = 0; v < nv; ++v) {
    if (movable[v]) {
      unknown[v].first = n;
      n += 2;
    } else if (!slide.empty() && slide[v].squaredNorm() > 0.0) {
      unknown[v] = {n, slide[v].normalized()};
      n += 1;
    }
  }
  std::vector<Vec2> P = pos;
  if (n == 0) return P;

  const double goal = goal_deg * kRadians;
  double energy = residuals(tris, P, unknown, goal, nullptr, nullptr);
  double lambda = 1e-3;
  std::vector<Eigen::Triplet<double>> triplets;
  Eigen::SparseMatrix<double> A(n, n);
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver;
  std::vector<int> analysed;  // the pattern of A that solver was analysed for
  for (int it = 0; it < iterations && energy > 0.0; ++it) {
    triplets.clear();
    Eigen::VectorXd Jtr = Eigen::VectorXd::Zero(n);
    residuals(tris, P, unknown, goal, &triplets, &Jtr);
    for (int i = 0; i < n; ++i) triplets.emplace_back(i, i, 0.0);  // every diagonal entry
    A.setFromTriplets(triplets.begin(), triplets.end());
    const Eigen::VectorXd diag = A.diagonal();
    const double scale = diag.maxCoeff();
    // The fill-reducing ordering depends on the pattern only, which stays while the same corners
    // lie below the goal.
    std::vector<int> pattern(A.outerIndexPtr(), A.outerIndexPtr() + n + 1);
    pattern.insert(pattern.end(), A.innerIndexPtr(), A.innerIndexPtr() + A.nonZeros());
    if (pattern != analysed) {
      solver.analyzePattern(A);
      analysed = std::move(pattern);
    }
    bool stepped = false;
    // Levenberg-Marquardt: raise the damping until a step lowers the energy.
    for (int tries = 0; tries < 12 && !stepped; ++tries) {
      Eigen::SparseMatrix<double> H = A;
      H.diagonal() += lambda * (diag.array() + 1e-9 * scale).matrix();
      solver.factorize(H);
      if (solver.info() != Eigen::Success) {
        lambda *= 4.0;
        continue;
      }
      const Eigen::VectorXd delta = solver.solve(-Jtr);
      std::vector<Vec2> Q = P;
      for (int v = 0; v < nv; ++v) {
        const Unknown& u = unknown[v];
        if (u.first < 0) continue;
        Q[v] += u.axis != Vec2::Zero() ? Vec2(delta(u.first) * u.axis)
                                       : Vec2(delta.segment<2>(u.first));
      }
      const double e = residuals(tris, Q, unknown, goal, nullptr, nullptr);
      if (e < energy) {
        stepped = true;
        const bool converged = energy - e < 1e-12 * energy;
        P = std::move(Q);
        energy = e;
        lambda = std::max(lambda / 3.0, 1e-9);
        if (converged) return P;
      } else {
        lambda *= 4.0;
      }
    }
    if (!stepped) break;
  }
  return P;
}

}  // namespace morphkit
