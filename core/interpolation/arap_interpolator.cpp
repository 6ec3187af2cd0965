// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/interpolation/arap_interpolator.h"

#include <Eigen/Dense>
#include <Eigen/SparseCholesky>
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "core/errors.h"
#include "core/geometry/pi.h"
#include "core/geometry/triangle_gradients.h"
#include "core/geometry/triangle_min_angle.h"
#include "core/geometry/vec2.h"
#include "core/geometry/vertex_components.h"

namespace morphkit {
namespace {

using Mat2 = Eigen::Matrix2d;
// Columns: the gradients of the three barycentric basis functions of a source triangle, so that
// B_f = [v0 v1 v2] * G^T for any placement v of its vertices.
using Gradients = Eigen::Matrix<double, 2, 3>;

// Degrees as (radians * 180) / pi, the rounding the rotation assignment was tuned with.
double min_angle_deg(const Points2& V, int a, int b, int c) {
  return triangle_min_angle(V.row(a), V.row(b), V.row(c)) * 180.0 / kPi;
}

Mat2 edge_matrix(const Points2& V, int a, int b, int c) {
  Mat2 E;
  E.col(0) = (V.row(b) - V.row(a)).transpose();
  E.col(1) = (V.row(c) - V.row(a)).transpose();
  return E;
}

Mat2 rotation(double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  Mat2 R;
  R << c, -s, s, c;
  return R;
}

void check_mesh(const CompatibleMesh& mesh) {
  const Eigen::Index n = mesh.source.rows();
  if (mesh.target.rows() != n) {
    throw InvalidInput("source has " + std::to_string(n) + " vertices but target has " +
                       std::to_string(mesh.target.rows()));
  }
  if (mesh.triangles.rows() == 0) throw InvalidInput("mesh has no triangles");
  if (mesh.triangles.minCoeff() < 0 || mesh.triangles.maxCoeff() >= n) {
    throw InvalidInput("triangle vertex index out of range");
  }
  for (Eigen::Index f = 0; f < mesh.triangles.rows(); ++f) {
    const int a = mesh.triangles(f, 0), b = mesh.triangles(f, 1), c = mesh.triangles(f, 2);
    for (const auto& [V, name] : {std::pair{&mesh.source, "source"}, {&mesh.target, "target"}}) {
      if (!(edge_matrix(*V, a, b, c).determinant() > 0)) {
        throw InvalidInput("triangle " + std::to_string(f) + " is flipped or degenerate in the " +
                           name + " mesh");
      }
    }
  }
}

/// A factorised weighted normal matrix of eq. 4.10.
struct WeightedSystem {
  Eigen::MatrixXd coupling;  // columns of L at the fixed vertices, without their rows
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver;
};

}  // namespace

struct ArapInterpolator::Impl {
  CompatibleMesh mesh;
  ArapOptions options;
  RotationAssignment assignment;
  std::vector<Gradients> gradients;
  std::vector<Mat2> stretch;   // S_f, symmetric positive definite
  Eigen::VectorXd weights;     // centroid weights w_i
  std::vector<int> component;  // vertex -> connected component (part)
  std::vector<int> fixed;      // per component the vertex eliminated from the system
  std::vector<int> reduced;    // vertex -> unknown index, -1 - k for component k's fixed vertex
  WeightedSystem system;       // factorised with unit weights
  mutable Eigen::Matrix<double, Eigen::Dynamic, 2> rhs, reduced_rhs;

  /// Factorises sum_f w_f G_f^T G_f without the fixed vertices.
  void factorise(const Eigen::VectorXd& w, WeightedSystem& out) const;
  /// Triangles f of V with det B_f <= ratio * det A_f(t): folded for ratio 0, squeezed to a
  /// sliver of their prescribed shape for a small ratio > 0.
  std::vector<int> squeezed(double t, const Points2& V, double ratio) const;
  /// Solves eq. 4.10 with triangle weights w at time t into out (translation not yet fixed).
  void solve(double t, const Eigen::VectorXd& w, const WeightedSystem& sys, Points2& out) const;
};

void ArapInterpolator::Impl::factorise(const Eigen::VectorXd& w, WeightedSystem& out) const {
  const int nv = static_cast<int>(mesh.source.rows());
  std::vector<Eigen::Triplet<double>> entries;
  const int nc = static_cast<int>(fixed.size());
  out.coupling = Eigen::MatrixXd::Zero(nv - nc, nc);
  for (Eigen::Index f = 0; f < mesh.triangles.rows(); ++f) {
    const Eigen::Matrix3d local = w[f] * (gradients[f].transpose() * gradients[f]);
    for (int i = 0; i < 3; ++i) {
      const int ri = reduced[mesh.triangles(f, i)];
      if (ri < 0) continue;
      for (int j = 0; j < 3; ++j) {
        const int rj = reduced[mesh.triangles(f, j)];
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

std::vector<int> ArapInterpolator::Impl::squeezed(double t, const Points2& V, double ratio) const {
  std::vector<int> out;
  const Mat2 I = Mat2::Identity();
  for (Eigen::Index f = 0; f < mesh.triangles.rows(); ++f) {
    const int a = mesh.triangles(f, 0), b = mesh.triangles(f, 1), c = mesh.triangles(f, 2);
    const double det_b =
        edge_matrix(V, a, b, c).determinant() / edge_matrix(mesh.source, a, b, c).determinant();
    if (!(det_b > ratio * ((1.0 - t) * I + t * stretch[f]).determinant())) {
      out.push_back(static_cast<int>(f));
    }
  }
  return out;
}

void ArapInterpolator::Impl::solve(double t, const Eigen::VectorXd& w, const WeightedSystem& sys,
                                   Points2& out) const {
  const int nv = static_cast<int>(mesh.source.rows());
  rhs.setZero(nv, 2);
  const Mat2 I = Mat2::Identity();
  for (Eigen::Index f = 0; f < mesh.triangles.rows(); ++f) {
    const Mat2 At = rotation(t * assignment.angles[f]) * ((1.0 - t) * I + t * stretch[f]);
    // d/dv of w ||V G^T - At||^2 gives G^T-weighted rows: rhs_i += w At g_i.
    const Eigen::Matrix<double, 2, 3> contribution = w[f] * (At * gradients[f]);
    for (int k = 0; k < 3; ++k) rhs.row(mesh.triangles(f, k)) += contribution.col(k).transpose();
  }
  const int nc = static_cast<int>(fixed.size());
  Eigen::Matrix<double, Eigen::Dynamic, 2> fixed_at(nc, 2);
  for (int k = 0; k < nc; ++k)
    fixed_at.row(k) = (1.0 - t) * mesh.source.row(fixed[k]) + t * mesh.target.row(fixed[k]);
  reduced_rhs.resize(nv - nc, 2);
  for (int i = 0; i < nv; ++i) {
    if (reduced[i] >= 0) reduced_rhs.row(reduced[i]) = rhs.row(i);
  }
  reduced_rhs -= sys.coupling * fixed_at;
  const Eigen::Matrix<double, Eigen::Dynamic, 2> x = sys.solver.solve(reduced_rhs);
  if (sys.solver.info() != Eigen::Success) throw SolverError("ARAP back-substitution failed");
  out.resize(nv, 2);
  for (int i = 0; i < nv; ++i) {
    if (reduced[i] >= 0) {
      out.row(i) = x.row(reduced[i]);
    } else {
      out.row(i) = fixed_at.row(-1 - reduced[i]);
    }
  }
}

ArapInterpolator::ArapInterpolator(const CompatibleMesh& mesh, const ArapOptions& options)
    : impl_(std::make_unique<Impl>()) {
  check_mesh(mesh);
  Impl& m = *impl_;
  m.mesh = mesh;
  m.options = options;
  const int nv = static_cast<int>(mesh.source.rows());
  const int nf = static_cast<int>(mesh.triangles.rows());
  if (options.anchor < -1 || options.anchor >= nv) {
    throw InvalidInput("anchor vertex " + std::to_string(options.anchor) + " out of range [0, " +
                       std::to_string(nv - 1) + "]");
  }
  Eigen::VectorXd beta(nf), min_angle(nf);
  m.gradients.resize(nf);
  m.stretch.resize(nf);
  m.weights = Eigen::VectorXd::Zero(nv);
  for (int f = 0; f < nf; ++f) {
    const int a = mesh.triangles(f, 0), b = mesh.triangles(f, 1), c = mesh.triangles(f, 2);
    const Mat2 P = edge_matrix(mesh.source, a, b, c);
    const Mat2 Pinv = P.inverse();
    const Mat2 A = edge_matrix(mesh.target, a, b, c) * Pinv;
    // 2D polar decomposition: the closest rotation to A turns by atan2(c - b, a + d); det A > 0
    // makes S = R^T A symmetric positive definite.
    beta[f] = std::atan2(A(1, 0) - A(0, 1), A(0, 0) + A(1, 1));
    m.stretch[f] = rotation(beta[f]).transpose() * A;
    m.stretch[f](0, 1) = m.stretch[f](1, 0) = 0.5 * (m.stretch[f](0, 1) + m.stretch[f](1, 0));
    m.gradients[f] = triangle_gradients(mesh.source.row(a), mesh.source.row(b), mesh.source.row(c));
    min_angle[f] =
        std::min(min_angle_deg(mesh.source, a, b, c), min_angle_deg(mesh.target, a, b, c));
    const double area = 0.5 * P.determinant();
    for (int k = 0; k < 3; ++k) m.weights[mesh.triangles(f, k)] += area;
  }
  m.weights /= m.weights.sum();
  m.assignment = assign_rotations(mesh.triangles, beta, min_angle, options.rotation);
  if (options.method == InterpolationMethod::linear) {
    m.assignment = RotationAssignment{Eigen::VectorXd::Zero(nf)};
    return;
  }

  // One fixed vertex per part (the normal matrix is singular otherwise): the anchor in its part,
  // else the part's first vertex.
  int nc = 1;
  m.component = vertex_components(mesh.triangles, nv, &nc);
  m.fixed.assign(nc, -1);
  if (options.anchor >= 0) m.fixed[m.component[options.anchor]] = options.anchor;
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

ArapInterpolator::~ArapInterpolator() = default;
ArapInterpolator::ArapInterpolator(ArapInterpolator&&) noexcept = default;
ArapInterpolator& ArapInterpolator::operator=(ArapInterpolator&&) noexcept = default;

Points2 ArapInterpolator::evaluate(double t) const {
  Points2 out;
  evaluate(t, out);
  return out;
}

void ArapInterpolator::evaluate(double t, Points2& out) const {
  // isnan first: an ordered comparison with NaN raises FE_INVALID, a SIGFPE under FP traps.
  if (std::isnan(t) || t < 0.0 || t > 1.0) {
    throw InvalidInput("time " + std::to_string(t) + " outside [0, 1]");
  }
  const Impl& m = *impl_;
  // Exact end frames by construction, whatever the rounding of the solve.
  if (t == 0.0) {
    out = m.mesh.source;
    return;
  }
  if (t == 1.0) {
    out = m.mesh.target;
    return;
  }
  const Points2 straight = (1.0 - t) * m.mesh.source + t * m.mesh.target;
  if (m.options.method == InterpolationMethod::linear) {
    out = straight;
    return;
  }
  const Eigen::VectorXd unit = Eigen::VectorXd::Ones(m.mesh.triangles.rows());
  m.solve(t, unit, m.system, out);
  // Untangling: eq. 4.10 is a least-squares compromise and can fold a triangle whose neighbours
  // pull apart. Every target map A_f(t) has a positive determinant, so raising the weight of the
  // folded triangles pulls them toward it; re-solve with the new weights until none is folded.
  const double ratio = m.options.untangle_ratio;
  std::vector<int> bad = m.squeezed(t, out, ratio);
  if (!bad.empty() && m.options.untangle_rounds > 0) {
    std::size_t best = m.squeezed(t, out, 0.0).size();
    Eigen::VectorXd w = unit;
    WeightedSystem sys;
    Points2 trial;
    for (int round = 0; round < m.options.untangle_rounds && best > 0; ++round) {
      for (int f : bad) w[f] *= m.options.untangle_factor;
      m.factorise(w, sys);
      m.solve(t, w, sys, trial);
      bad = m.squeezed(t, trial, ratio);
      const std::size_t folded = m.squeezed(t, trial, 0.0).size();
      if (folded < best) {
        best = folded;
        out = trial;
      }
    }
  }
  if (m.fixed.size() == 1) {
    if (m.options.anchor < 0) {
      const Eigen::RowVector2d shift = m.weights.transpose() * (straight - out);
      out.rowwise() += shift;
    }
    return;
  }
  // Several parts: each part without the anchor has its own centroid on a straight line.
  const int nc = static_cast<int>(m.fixed.size());
  Eigen::Matrix<double, Eigen::Dynamic, 2> shift = Eigen::MatrixXd::Zero(nc, 2);
  Eigen::VectorXd weight = Eigen::VectorXd::Zero(nc);
  for (Eigen::Index i = 0; i < out.rows(); ++i) {
    shift.row(m.component[i]) += m.weights[i] * (straight.row(i) - out.row(i));
    weight[m.component[i]] += m.weights[i];
  }
  const int anchored = m.options.anchor >= 0 ? m.component[m.options.anchor] : -1;
  for (Eigen::Index i = 0; i < out.rows(); ++i) {
    const int k = m.component[i];
    if (k != anchored && weight[k] > 0.0) out.row(i) += shift.row(k) / weight[k];
  }
}

Eigen::VectorXd ArapInterpolator::rotations(double t) const { return t * impl_->assignment.angles; }

const RotationAssignment& ArapInterpolator::rotation_assignment() const {
  return impl_->assignment;
}

Points2 arap_interpolate(const CompatibleMesh& mesh, double t, const ArapOptions& options) {
  return ArapInterpolator(mesh, options).evaluate(t);
}

}  // namespace morphkit
