// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/interpolation/arap_interpolator.h"

#include <Eigen/Dense>
#include <cmath>
#include <string>
#include <vector>

#include "core/errors.h"
#include "core/geometry/edge_matrix.h"
#include "core/geometry/rotation_matrix.h"
#include "core/interpolation/arap_frame_solver.h"
#include "core/interpolation/triangle_maps.h"

namespace morphkit {
namespace {

using Mat2 = Eigen::Matrix2d;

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

}  // namespace

struct ArapInterpolator::Impl {
  CompatibleMesh mesh;
  ArapOptions options;
  RotationAssignment assignment;
  std::vector<Mat2> stretch;  // S_f, symmetric positive definite
  int fixed = 0;              // the vertex the solve prescribes (in its part; see ArapFrameSolver)
  std::unique_ptr<ArapFrameSolver> solver;
  mutable std::vector<Mat2> maps;  // A_f(t)
  mutable Eigen::VectorXd dets;    // det ((1 - t) I + t S_f)
};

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
  TriangleMaps maps = triangle_maps(mesh.source, mesh.target, mesh.triangles);
  m.stretch = std::move(maps.stretches);
  m.assignment = assign_rotations(mesh.triangles, maps.angles, maps.min_angles, options.rotation);
  if (options.method == InterpolationMethod::linear) {
    m.assignment = RotationAssignment{Eigen::VectorXd::Zero(nf)};
    return;
  }
  m.fixed = options.anchor >= 0 ? options.anchor : 0;
  m.solver = std::make_unique<ArapFrameSolver>(mesh.source, mesh.triangles, m.fixed,
                                               untangle_options(options));
  m.maps.resize(nf);
  m.dets.resize(nf);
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
  const Mat2 I = Mat2::Identity();
  for (std::size_t f = 0; f < m.maps.size(); ++f) {
    const Mat2 stretch = (1.0 - t) * I + t * m.stretch[f];
    m.maps[f] = rotation_matrix(t * m.assignment.angles[f]) * stretch;
    m.dets[f] = stretch.determinant();
  }
  const std::vector<int>& fixed = m.solver->fixed_vertices();
  const int nc = static_cast<int>(fixed.size());
  Eigen::Matrix<double, Eigen::Dynamic, 2> fixed_at(nc, 2);
  for (int k = 0; k < nc; ++k)
    fixed_at.row(k) = (1.0 - t) * m.mesh.source.row(fixed[k]) + t * m.mesh.target.row(fixed[k]);
  m.solver->solve(m.maps, m.dets, fixed_at, out);
  const Eigen::VectorXd& w = m.solver->centroid_weights();
  if (nc == 1) {
    if (m.options.anchor < 0) {
      const Eigen::RowVector2d shift = w.transpose() * (straight - out);
      out.rowwise() += shift;
    }
    return;
  }
  // Several parts: each part without the anchor has its own centroid on a straight line.
  const std::vector<int>& component = m.solver->components();
  Eigen::Matrix<double, Eigen::Dynamic, 2> shift = Eigen::MatrixXd::Zero(nc, 2);
  Eigen::VectorXd weight = Eigen::VectorXd::Zero(nc);
  for (Eigen::Index i = 0; i < out.rows(); ++i) {
    shift.row(component[i]) += w[i] * (straight.row(i) - out.row(i));
    weight[component[i]] += w[i];
  }
  const int anchored = m.options.anchor >= 0 ? component[m.options.anchor] : -1;
  for (Eigen::Index i = 0; i < out.rows(); ++i) {
    const int k = component[i];
    if (k != anchored && weight[k] > 0.0) out.row(i) += shift.row(k) / weight[k];
  }
}

Eigen::VectorXd ArapInterpolator::rotations(double t) const { return t * impl_->assignment.angles; }

const RotationAssignment& ArapInterpolator::rotation_assignment() const {
  return impl_->assignment;
}

UntangleOptions untangle_options(const ArapOptions& options) {
  return {options.untangle_rounds, options.untangle_factor, options.untangle_ratio};
}

Points2 arap_interpolate(const CompatibleMesh& mesh, double t, const ArapOptions& options) {
  return ArapInterpolator(mesh, options).evaluate(t);
}

}  // namespace morphkit
