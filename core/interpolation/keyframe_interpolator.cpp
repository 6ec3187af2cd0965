// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/interpolation/keyframe_interpolator.h"

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <string>

#include "core/errors.h"
#include "core/geometry/pi.h"
#include "core/geometry/rotation_matrix.h"
#include "core/interpolation/arap_frame_solver.h"
#include "core/interpolation/keyframe_spline.h"
#include "core/interpolation/triangle_maps.h"

namespace morphkit {
namespace {

using Mat2 = Eigen::Matrix2d;

std::vector<double> keyframe_times(const KeyframeOptions& o, int count) {
  if (o.times.empty()) {
    std::vector<double> times(count);
    for (int j = 0; j < count; ++j) times[j] = static_cast<double>(j) / (count - 1);
    return times;
  }
  if (static_cast<int>(o.times.size()) != count) {
    throw InvalidInput(std::to_string(o.times.size()) + " keyframe times for " +
                       std::to_string(count) + " keyframes");
  }
  for (std::size_t j = 0; j < o.times.size(); ++j) {
    const double t = o.times[j];
    if (!std::isfinite(t) || t < 0.0 || t > 1.0 || (j > 0 && !(t > o.times[j - 1]))) {
      throw InvalidInput("keyframe times must be strictly increasing in [0, 1]");
    }
  }
  return o.times;
}

// f(S) of a symmetric 2 by 2 matrix: Q diag(f(lambda)) Q^T.
template <class F>
Mat2 symmetric_function(const Mat2& S, F f) {
  Eigen::SelfAdjointEigenSolver<Mat2> eigen;
  eigen.computeDirect(S);
  const Eigen::Vector2d lambda = eigen.eigenvalues().unaryExpr(f);
  return eigen.eigenvectors() * lambda.asDiagonal() * eigen.eigenvectors().transpose();
}

}  // namespace

struct KeyframeInterpolator::Impl {
  KeyframeMesh mesh;
  KeyframeOptions options;
  std::vector<double> times;
  std::vector<ArapInterpolator> segments;
  std::vector<Eigen::VectorXd> cumulative;  // per keyframe: sum of the earlier segments' angles
  bool two_shapes = false;                  // K = 2 without loop: the pair's interpolator
  std::unique_ptr<KeyframeSpline> spline;   // smooth mode, K > 2 or loop
  std::unique_ptr<ArapFrameSolver> solver;  // smooth arap
  mutable Eigen::VectorXd values;
  mutable std::vector<Mat2> maps;
  mutable Eigen::VectorXd dets;

  int shape(int j) const { return j % static_cast<int>(mesh.shapes.size()); }
  bool smooth() const {
    return options.interpolation == KeyframeInterpolation::smooth && !two_shapes;
  }
  bool linear() const { return options.arap.method == InterpolationMethod::linear; }
  /// The segment of t and its local time u in [0, 1].
  std::pair<int, double> local(double t) const {
    const int s = KeyframeSpline::segment(times, t);
    const double u = (t - times[s]) / (times[s + 1] - times[s]);
    return {s, std::clamp(u, 0.0, 1.0)};
  }
  void build_spline();
};

void KeyframeInterpolator::Impl::build_spline() {
  const int count = static_cast<int>(times.size());
  const int nf = static_cast<int>(mesh.triangles.rows());
  const int nv = static_cast<int>(mesh.shapes[0].rows());
  if (linear()) {
    Eigen::MatrixXd V(2 * nv, count);
    for (int j = 0; j < count; ++j) {
      const Points2& P = mesh.shapes[shape(j)];
      for (int i = 0; i < nv; ++i) V.block<2, 1>(2 * i, j) = P.row(i).transpose();
    }
    spline = std::make_unique<KeyframeSpline>(times, std::move(V), options.loop);
    return;
  }
  const int anchor = options.arap.anchor;
  solver = std::make_unique<ArapFrameSolver>(
      mesh.shapes[0], mesh.triangles, anchor >= 0 ? anchor : 0, untangle_options(options.arap));
  if (solver->fixed_vertices().size() > 1) {
    throw InvalidInput("keyframe interpolation of a mesh of several parts is not supported yet");
  }
  // Channels: theta and (log S)_00, _01, _11 per triangle, then the anchor's x and y.
  Eigen::MatrixXd channels(4 * nf + 2, count);
  Eigen::VectorXd theta = Eigen::VectorXd::Zero(nf);
  for (int j = 0; j < count; ++j) {
    const Points2& P = mesh.shapes[shape(j)];
    if (j > 0) {
      const Eigen::VectorXd& beta = segments[j - 1].rotation_assignment().angles;
      const TriangleMaps m = triangle_maps(mesh.shapes[0], P, mesh.triangles);
      for (int f = 0; f < nf; ++f) {
        const double phi = shape(j) == 0 ? 0.0 : m.angles[f];
        const double turns = std::round((theta[f] + beta[f] - phi) / (2 * kPi));
        theta[f] = phi + 2 * kPi * turns;
        // log S: a spline of S itself can overshoot out of the positive definite matrices.
        const Mat2 L =
            shape(j) == 0 ? Mat2::Zero() : symmetric_function(m.stretches[f], [](double x) {
              // S is positive definite; rounding never gives log(0).
              return std::log(std::max(x, 1e-300));
            });
        channels.block<4, 1>(4 * f, j) << theta[f], L(0, 0), L(0, 1), L(1, 1);
      }
    } else {
      channels.col(j).head(4 * nf).setZero();
    }
    const Eigen::RowVector2d at =
        anchor >= 0 ? Eigen::RowVector2d(P.row(anchor))
                    : Eigen::RowVector2d(solver->centroid_weights().transpose() * P);
    channels.block<2, 1>(4 * nf, j) = at.transpose();
  }
  spline = std::make_unique<KeyframeSpline>(times, std::move(channels), options.loop);
  maps.resize(nf);
  dets.resize(nf);
}

KeyframeInterpolator::KeyframeInterpolator(const KeyframeMesh& mesh, const KeyframeOptions& options)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  const int k = static_cast<int>(mesh.shapes.size());
  if (k < 2) throw InvalidInput("a keyframe sequence needs at least 2 shapes");
  const int nsegments = options.loop ? k : k - 1;
  m.mesh = mesh;
  m.options = options;
  m.times = keyframe_times(options, nsegments + 1);
  if (!options.turns_deg.empty() && static_cast<int>(options.turns_deg.size()) != nsegments) {
    throw InvalidInput(std::to_string(options.turns_deg.size()) + " turns for " +
                       std::to_string(nsegments) + " segments");
  }
  m.two_shapes = k == 2 && !options.loop;
  m.cumulative.push_back(Eigen::VectorXd::Zero(mesh.triangles.rows()));
  for (int s = 0; s < nsegments; ++s) {
    ArapOptions o = options.arap;
    if (!options.turns_deg.empty()) o.rotation.turn_deg = options.turns_deg[s];
    const int to = (s + 1) % k;
    try {
      m.segments.emplace_back(mesh.pair(s, to), o);
    } catch (const InvalidInput& e) {
      if (k == 2) throw;  // the two-shape messages, unchanged
      throw InvalidInput("shapes " + std::to_string(s) + " and " + std::to_string(to) + ": " +
                         e.what());
    }
    m.cumulative.push_back(m.cumulative.back() + m.segments.back().rotations(1.0));
  }
  if (m.smooth()) m.build_spline();
}

KeyframeInterpolator::~KeyframeInterpolator() = default;
KeyframeInterpolator::KeyframeInterpolator(KeyframeInterpolator&&) noexcept = default;
KeyframeInterpolator& KeyframeInterpolator::operator=(KeyframeInterpolator&&) noexcept = default;

Points2 KeyframeInterpolator::evaluate(double t) const {
  // isnan first: an ordered comparison with NaN raises FE_INVALID, a SIGFPE under FP traps.
  if (std::isnan(t) || t < 0.0 || t > 1.0) {
    throw InvalidInput("time " + std::to_string(t) + " outside [0, 1]");
  }
  const Impl& m = *impl_;
  const std::vector<double>& T = m.times;
  if (t <= T.front()) return m.mesh.shapes[0];
  if (t >= T.back()) return m.mesh.shapes[m.shape(static_cast<int>(T.size()) - 1)];
  const auto [s, u] = m.local(t);
  if (t == T[s]) return m.mesh.shapes[m.shape(s)];
  if (!m.smooth()) return m.segments[s].evaluate(u);
  m.spline->evaluate(t, m.values);
  const int nv = static_cast<int>(m.mesh.shapes[0].rows());
  Points2 out(nv, 2);
  if (m.linear()) {
    for (int i = 0; i < nv; ++i) out.row(i) = m.values.segment<2>(2 * i).transpose();
    return out;
  }
  for (std::size_t f = 0; f < m.maps.size(); ++f) {
    const Eigen::Vector4d c = m.values.segment<4>(4 * static_cast<Eigen::Index>(f));
    Mat2 L;
    L << c[1], c[2], c[2], c[3];
    m.maps[f] = rotation_matrix(c[0]) * symmetric_function(L, [](double x) { return std::exp(x); });
    m.dets[f] = std::exp(L.trace());
  }
  const Eigen::RowVector2d anchor = m.values.tail<2>().transpose();
  m.solver->solve(m.maps, m.dets, anchor, out);
  if (m.options.arap.anchor < 0) {
    const Eigen::RowVector2d centroid = m.solver->centroid_weights().transpose() * out;
    out.rowwise() += anchor - centroid;
  }
  return out;
}

Eigen::VectorXd KeyframeInterpolator::rotations(double t) const {
  const Impl& m = *impl_;
  const auto [s, u] = m.local(std::clamp(t, m.times.front(), m.times.back()));
  if (m.two_shapes) return m.segments[0].rotations(u);
  if (m.linear()) return Eigen::VectorXd::Zero(m.mesh.triangles.rows());
  if (!m.smooth()) return m.cumulative[s] + m.segments[s].rotations(u);
  m.spline->evaluate(t, m.values);
  Eigen::VectorXd out(m.mesh.triangles.rows());
  for (Eigen::Index f = 0; f < out.size(); ++f) out[f] = m.values[4 * f];
  return out;
}

const std::vector<double>& KeyframeInterpolator::times() const { return impl_->times; }

int KeyframeInterpolator::keyframe_shape(int j) const { return impl_->shape(j); }

std::vector<RotationAssignment> KeyframeInterpolator::rotation_assignments() const {
  std::vector<RotationAssignment> out;
  for (const ArapInterpolator& s : impl_->segments) out.push_back(s.rotation_assignment());
  return out;
}

}  // namespace morphkit
