// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/interpolation/arap_frame_solver.h"

#include <Eigen/Dense>
#include <Eigen/SparseCholesky>
#include <string>

#include "core/errors.h"
#include "core/geometry/edge_matrix.h"
#include "core/geometry/triangle_gradients.h"
#include "core/geometry/vertex_components.h"

namespace morphkit {
namespace {

using Mat2 = Eigen::Matrix2d;
// Columns: the gradients of the three barycentric basis functions of a rest triangle, so that
// B_f = [v0 v1 v2] * G^T for any placement v of its vertices.
using Gradients = Eigen::Matrix<double, 2, 3>;

/// A factorised weighted normal matrix of eq. 4.10.
struct WeightedSystem {
  Eigen::MatrixXd coupling;  // columns of L at the fixed vertices, without their rows
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver;
};

}  // namespace

struct ArapFrameSolver::Impl {
  Points2 rest;
  Triangles F;
  std::vector<int> component;  // vertex -> connected component (part)
  std::vector<int> fixed;      // per part the vertex eliminated from the system
  UntangleOptions untangle;
  std::vector<Gradients> gradients;
  Eigen::VectorXd weights;   // centroid weights w_i
  std::vector<int> reduced;  // vertex -> unknown index, -1 - k for part k's fixed vertex
  WeightedSystem system;     // factorised with unit weights
  mutable Eigen::Matrix<double, Eigen::Dynamic, 2> rhs, reduced_rhs;

  /// Factorises sum_f w_f G_f^T G_f without the fixed vertices.
  void factorise(const Eigen::VectorXd& w, WeightedSystem& out) const;
  /// Triangles f of V with det B_f <= ratio * map_dets[f]: folded for ratio 0, squeezed to a
  /// sliver of their prescribed shape for a small ratio > 0.
  std::vector<int> squeezed(const Eigen::VectorXd& map_dets, const Points2& V, double ratio) const;
  /// Solves eq. 4.10 with triangle weights w into out.
  void solve(const std::vector<Mat2>& maps,
             const Eigen::Matrix<double, Eigen::Dynamic, 2>& fixed_at, const Eigen::VectorXd& w,
             const WeightedSystem& sys, Points2& out) const;
};

void ArapFrameSolver::Impl::factorise(const Eigen::VectorXd& w, WeightedSystem& out) const {
  const int nv = static_cast<int>(rest.rows());
  std::vector<Eigen::Triplet<double>> entries;
  const int nc = static_cast<int>(fixed.size());
  out.coupling = Eigen::MatrixXd::Zero(nv - nc, nc);
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    const Eigen::Matrix3d local = w[f] * (gradients[f].transpose() * gradients[f]);
    for (int i = 0; i < 3; ++i) {
      const int ri = reduced[F(f, i)];
      if (ri < 0) continue;
      for (int j = 0; j < 3; ++j) {
        const int rj = reduced[F(f, j)];
        if (rj >= 0) {
          entries.emplace_back(ri, rj, local(i, j));
        } else {
          out.coupling(ri, -1 - rj) += local(i, j);
        }
      }
    }
  }
  Eigen::SparseMatrix<double> L(nv - nc, nv - nc);
  L.setFromTriplets(entries.begin(), entries.end());
  out.solver.compute(L);
  if (out.solver.info() != Eigen::Success) {
    throw SolverError("ARAP normal matrix factorisation failed (is the mesh connected?)");
  }
}

std::vector<int> ArapFrameSolver::Impl::squeezed(const Eigen::VectorXd& map_dets, const Points2& V,
                                                 double ratio) const {
  std::vector<int> out;
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    const int a = F(f, 0), b = F(f, 1), c = F(f, 2);
    const double det_b =
        edge_matrix(V, a, b, c).determinant() / edge_matrix(rest, a, b, c).determinant();
    if (!(det_b > ratio * map_dets[f])) out.push_back(static_cast<int>(f));
  }
  return out;
}

void ArapFrameSolver::Impl::solve(const std::vector<Mat2>& maps,
                                  const Eigen::Matrix<double, Eigen::Dynamic, 2>& fixed_at,
                                  const Eigen::VectorXd& w, const WeightedSystem& sys,
                                  Points2& out) const {
  const int nv = static_cast<int>(rest.rows());
  rhs.setZero(nv, 2);
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    // d/dv of w ||V G^T - M||^2 gives G^T-weighted rows: rhs_i += w M g_i.
    const Eigen::Matrix<double, 2, 3> contribution = w[f] * (maps[f] * gradients[f]);
    for (int k = 0; k < 3; ++k) rhs.row(F(f, k)) += contribution.col(k).transpose();
  }
  const int nc = static_cast<int>(fixed.size());
  reduced_rhs.resize(nv - nc, 2);
  for (int i = 0; i < nv; ++i) {
    if (reduced[i] >= 0) reduced_rhs.row(reduced[i]) = rhs.row(i);
  }
  reduced_rhs -= sys.coupling * fixed_at;
  const Eigen::Matrix<double, Eigen::Dynamic, 2> x = sys.solver.solve(reduced_rhs);
  if (sys.solver.info() != Eigen::Success) throw SolverError("ARAP back-substitution failed");
  out.resize(nv, 2);
  for (int i = 0; i < nv; ++i)
    out.row(i) = reduced[i] >= 0 ? x.row(reduced[i]) : fixed_at.row(-1 - reduced[i]);
}

ArapFrameSolver::ArapFrameSolver(const Points2& rest, const Triangles& F, int fixed,
                                 const UntangleOptions& untangle)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.rest = rest;
  m.F = F;
  m.untangle = untangle;
  const int nv = static_cast<int>(rest.rows());
  const int nf = static_cast<int>(F.rows());
  m.gradients.resize(nf);
  m.weights = Eigen::VectorXd::Zero(nv);
  for (int f = 0; f < nf; ++f) {
    const int a = F(f, 0), b = F(f, 1), c = F(f, 2);
    m.gradients[f] = triangle_gradients(rest.row(a), rest.row(b), rest.row(c));
    const double area = 0.5 * edge_matrix(rest, a, b, c).determinant();
    for (int k = 0; k < 3; ++k) m.weights[F(f, k)] += area;
  }
  m.weights /= m.weights.sum();
  // One fixed vertex per part (the normal matrix is singular otherwise): `fixed` in its part,
  // else the part's first vertex.
  int nc = 1;
  m.component = vertex_components(F, nv, &nc);
  m.fixed.assign(nc, -1);
  m.fixed[m.component[fixed]] = fixed;
  for (int i = 0; i < nv; ++i) {
    if (m.fixed[m.component[i]] < 0) m.fixed[m.component[i]] = i;
  }
  m.reduced.assign(nv, 0);  // 0: an unknown, numbered below
  for (int k = 0; k < nc; ++k) m.reduced[m.fixed[k]] = -1 - k;
  for (int i = 0, k = 0; i < nv; ++i) {
    if (m.reduced[i] >= 0) m.reduced[i] = k++;
  }
  m.factorise(Eigen::VectorXd::Ones(nf), m.system);
  m.rhs.resize(nv, 2);
}

ArapFrameSolver::~ArapFrameSolver() = default;
ArapFrameSolver::ArapFrameSolver(ArapFrameSolver&&) noexcept = default;
ArapFrameSolver& ArapFrameSolver::operator=(ArapFrameSolver&&) noexcept = default;

void ArapFrameSolver::solve(const std::vector<Mat2>& maps, const Eigen::VectorXd& map_dets,
                            const Eigen::Matrix<double, Eigen::Dynamic, 2>& fixed_at,
                            Points2& out) const {
  const Impl& m = *impl_;
  if (fixed_at.rows() != static_cast<Eigen::Index>(m.fixed.size())) {
    throw InvalidInput("ARAP solve: " + std::to_string(fixed_at.rows()) +
                       " fixed positions for a mesh of " + std::to_string(m.fixed.size()) +
                       " part(s)");
  }
  const Eigen::VectorXd unit = Eigen::VectorXd::Ones(m.F.rows());
  m.solve(maps, fixed_at, unit, m.system, out);
  // Untangling: eq. 4.10 is a least-squares compromise and can fold a triangle whose neighbours
  // pull apart. Every prescribed map has a positive determinant, so raising the weight of the
  // folded triangles pulls them toward it; re-solve with the new weights until none is folded.
  const double ratio = m.untangle.ratio;
  std::vector<int> bad = m.squeezed(map_dets, out, ratio);
  if (bad.empty() || m.untangle.rounds <= 0) return;
  std::size_t best = m.squeezed(map_dets, out, 0.0).size();
  Eigen::VectorXd w = unit;
  WeightedSystem sys;
  Points2 trial;
  for (int round = 0; round < m.untangle.rounds && best > 0; ++round) {
    for (int f : bad) w[f] *= m.untangle.factor;
    m.factorise(w, sys);
    m.solve(maps, fixed_at, w, sys, trial);
    bad = m.squeezed(map_dets, trial, ratio);
    const std::size_t folded = m.squeezed(map_dets, trial, 0.0).size();
    if (folded < best) {
      best = folded;
      out = trial;
    }
  }
}

const Eigen::VectorXd& ArapFrameSolver::centroid_weights() const { return impl_->weights; }
const std::vector<int>& ArapFrameSolver::fixed_vertices() const { return impl_->fixed; }
const std::vector<int>& ArapFrameSolver::components() const { return impl_->component; }

}  // namespace morphkit
