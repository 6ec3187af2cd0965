// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/triangulation/modulus_angle_bound.h"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include <Eigen/Cholesky>
#include <Eigen/Dense>
#include <Eigen/SparseCholesky>

#include "core/errors.h"
#include "core/geometry/pi.h"
#include "core/triangulation/mesh_components.h"

namespace morphkit {
namespace {

constexpr int kMaxInputVertices = 32;
constexpr int kGridSteps = 20;
constexpr double kAngleStep = 0.5;

// Edge vectors from corner 0 of the triangle with angles alpha, beta (radians) at corners 0, 1.
Eigen::Matrix2d triangle_edges(double alpha, double beta) {
  const double length = std::sin(beta) / std::sin(alpha + beta);
  Eigen::Matrix2d e;
  e << 1.0, length * std::cos(alpha), 0.0, length * std::sin(alpha);
  return e;
}

// K(theta): the largest singular-value ratio of the affine map between two triangles with all
// angles >= theta, over a grid of angle triples (the extreme shapes are on it).
double max_affine_distortion(double theta_deg) {
  const double pi = kPi;
  const double theta = theta_deg * pi / 180.0, span = pi - 3.0 * theta;
  std::vector<Eigen::Matrix2d> shapes;
  for (int i = 0; i <= kGridSteps; ++i) {
    for (int j = 0; j <= kGridSteps; ++j) {
      const double alpha = theta + span * i / kGridSteps, beta = theta + span * j / kGridSteps;
      if (pi - alpha - beta >= theta - 1e-12) shapes.push_back(triangle_edges(alpha, beta));
    }
  }
  double worst = 1.0;
  for (const Eigen::Matrix2d& from : shapes) {
    const Eigen::Matrix2d inverse = from.inverse();
    for (const Eigen::Matrix2d& to : shapes) {
      const Eigen::Vector2d s = Eigen::JacobiSVD<Eigen::Matrix2d>(to * inverse).singularValues();
      worst = std::max(worst, s(0) / s(1));
    }
  }
  return worst;
}

// Schur complement of one mesh's P1 (cotangent) stiffness matrix onto its boundary loop: the
// Dirichlet energy of the harmonic extension of boundary values g is g^T S g.
Eigen::MatrixXd boundary_stiffness(const Points2& P, const Triangles& F,
                                   const std::vector<int>& boundary) {
  const long n = P.rows();
  std::vector<int> slot(n, -1);  // boundary position, or -(interior index) - 2
  for (std::size_t i = 0; i < boundary.size(); ++i) slot[boundary[i]] = static_cast<int>(i);
  int interior = 0;
  for (long v = 0; v < n; ++v)
    if (slot[v] == -1) slot[v] = -(interior++) - 2;
  const long nb = static_cast<long>(boundary.size());
  Eigen::MatrixXd Kbb = Eigen::MatrixXd::Zero(nb, nb);
  Eigen::MatrixXd Kib = Eigen::MatrixXd::Zero(interior, nb);
  std::vector<Eigen::Triplet<double>> kii;
  auto add = [&](int i, int j, double w) {
    const int si = slot[i], sj = slot[j];
    if (si >= 0 && sj >= 0) {
      Kbb(si, sj) += w;
    } else if (si < 0 && sj >= 0) {
      Kib(-si - 2, sj) += w;
    } else if (si < 0 && sj < 0) {
      kii.emplace_back(-si - 2, -sj - 2, w);
    }
  };
  for (long t = 0; t < F.rows(); ++t) {
    for (int k = 0; k < 3; ++k) {
      const int i = F(t, k), j = F(t, (k + 1) % 3), l = F(t, (k + 2) % 3);
      const Eigen::RowVector2d u = P.row(i) - P.row(l), v = P.row(j) - P.row(l);
      const double w = 0.5 * u.dot(v) / std::abs(u.x() * v.y() - u.y() * v.x());
      add(i, j, -w);
      add(j, i, -w);
      add(i, i, w);
      add(j, j, w);
    }
  }
  if (interior == 0) return Kbb;
  Eigen::SparseMatrix<double> Kii(interior, interior);
  Kii.setFromTriplets(kii.begin(), kii.end());
  const Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(Kii);
  if (ldlt.info() != Eigen::Success) throw InvalidInput("mesh: singular stiffness matrix");
  const Eigen::MatrixXd X = ldlt.solve(Kib);
  return Kbb - Kib.transpose() * X;
}

// Discrete conductance between the boundary arcs [p0, p1] and [p2, p3] (positions in the loop,
// cyclic, inclusive), the rest of the boundary free (insulated).
double conductance(const Eigen::MatrixXd& S, int p0, int p1, int p2, int p3) {
  const int nb = static_cast<int>(S.rows());
  std::vector<int> value(nb, -1);  // 0, 1, or -1 (free)
  for (int p = p0;; p = (p + 1) % nb) {
    value[p] = 0;
    if (p == p1) break;
  }
  for (int p = p2;; p = (p + 1) % nb) {
    value[p] = 1;
    if (p == p3) break;
  }
  std::vector<int> free;
  for (int p = 0; p < nb; ++p)
    if (value[p] < 0) free.push_back(p);
  Eigen::VectorXd u(nb);
  for (int p = 0; p < nb; ++p) u(p) = value[p] == 1 ? 1.0 : 0.0;
  if (!free.empty()) {
    const int m = static_cast<int>(free.size());
    Eigen::MatrixXd A(m, m);
    Eigen::VectorXd rhs = Eigen::VectorXd::Zero(m);
    for (int i = 0; i < m; ++i) {
      for (int j = 0; j < m; ++j) A(i, j) = S(free[i], free[j]);
      for (int p = 0; p < nb; ++p)
        if (value[p] == 1) rhs(i) -= S(free[i], p);
    }
    const Eigen::VectorXd x = A.llt().solve(rhs);
    for (int i = 0; i < m; ++i) u(free[i]) = x(i);
  }
  return u.dot(S * u);
}

}  // namespace

ModulusAngleBound modulus_angle_bound(const CompatibleMesh& mesh) {
  if (!mesh.holes.empty()) {
    const std::vector<MeshComponent> parts = mesh_components(mesh);
    std::size_t holes = 0;
    for (const MeshComponent& part : parts) holes += part.holes.size();
    const auto count = [](std::size_t k, const char* one, const char* many) {
      return std::to_string(k) + " " + (k == 1 ? one : many);
    };
    throw InvalidInput("modulus bound: simply-connected meshes only (this one has " +
                       (parts.size() > 1 ? count(parts.size(), "part", "parts") + ", " : "") +
                       count(holes, "hole", "holes") + ")");
  }
  const int n = mesh.num_input_vertices;
  if (n > kMaxInputVertices)
    throw InvalidInput("modulus bound: " + std::to_string(n) + " input vertices (at most " +
                       std::to_string(kMaxInputVertices) + ")");
  const long rows = mesh.source.rows();
  if (mesh.target.rows() != rows) throw InvalidInput("source and target differ in vertex count");
  for (long t = 0; t < mesh.triangles.rows(); ++t)
    for (int k = 0; k < 3; ++k)
      if (mesh.triangles(t, k) < 0 || mesh.triangles(t, k) >= rows)
        throw InvalidInput("triangle index out of range");
  // Input vertex i sits at position at[i] of the boundary loop (in order 0..n-1).
  std::vector<int> at(n, -1);
  for (std::size_t p = 0; p < mesh.boundary.size(); ++p) {
    const int v = mesh.boundary[p];
    if (v < 0 || v >= rows) throw InvalidInput("boundary index out of range");
    if (v < n) at[v] = static_cast<int>(p);
  }
  if (std::find(at.begin(), at.end(), -1) != at.end())
    throw InvalidInput("an input vertex is not on the boundary");

  ModulusAngleBound bound;
  if (n < 4) return bound;
  const Eigen::MatrixXd S[2] = {boundary_stiffness(mesh.source, mesh.triangles, mesh.boundary),
                                boundary_stiffness(mesh.target, mesh.triangles, mesh.boundary)};
  for (int a = 0; a < n; ++a)
    for (int b = a + 1; b < n; ++b)
      for (int c = b + 1; c < n; ++c)
        for (int d = c + 1; d < n; ++d) {
          // Per mesh, M = conductance between a..b and c..d lies in [1 / conjugate, direct].
          double low[2], high[2];
          for (int side = 0; side < 2; ++side) {
            high[side] = conductance(S[side], at[a], at[b], at[c], at[d]);
            low[side] = 1.0 / conductance(S[side], at[b], at[c], at[d], at[a]);
          }
          const double k = std::max(low[0] / high[1], low[1] / high[0]);
          if (k > bound.distortion) {
            bound.distortion = k;
            bound.vertices = {a, b, c, d};
          }
        }
  // The smallest theta (a multiple of kAngleStep) whose K(theta) is below the bound: no mesh
  // has all angles >= theta. K falls as theta rises (fewer shapes), down to 1 at 60 degrees.
  int low = 0, high = static_cast<int>(60.0 / kAngleStep);  // K(low) >= bound > K(high)
  if (!(bound.distortion > 1.0)) return bound;
  while (high - low > 1) {
    const int mid = (low + high) / 2;
    (max_affine_distortion(mid * kAngleStep) >= bound.distortion ? low : high) = mid;
  }
  bound.angle_deg = high * kAngleStep;
  return bound;
}

}  // namespace morphkit
