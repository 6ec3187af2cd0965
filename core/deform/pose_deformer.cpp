// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/deform/pose_deformer.h"

#include <Eigen/Dense>
#include <Eigen/SparseCholesky>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <unordered_map>

#include "core/deform/part_overlaps.h"
#include "core/deform/skeleton_binding.h"
#include "core/deform/untangler.h"
#include "core/errors.h"
#include "core/geometry/count_inverted_triangles.h"
#include "core/geometry/mean_edge_length.h"
#include "core/geometry/point_triangle_distance.h"
#include "core/geometry/vec2.h"

namespace morphkit {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

std::string pixels_text(double d) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.1f", d);
  return buffer;
}

struct BoneMap {
  double c = 1, s = 0;  // rotation
  Vec2 t = Vec2::Zero();
  bool identity = true;
  Vec2 apply(const Vec2& p) const {
    return {c * p.x() - s * p.y() + t.x(), s * p.x() + c * p.y() + t.y()};
  }
  // The displacement apply(p) - p, exactly zero for the identity map.
  Vec2 displacement(const Vec2& p) const {
    return {(c - 1) * p.x() - s * p.y() + t.x(), s * p.x() + (c - 1) * p.y() + t.y()};
  }
};

struct Neighbour {
  int vertex;
  double weight;
};

}  // namespace

struct PoseDeformer::Impl {
  Points2 rest;
  Triangles F;
  Joints2 rest_joints;
  PoseDeformOptions options;
  SkeletonBinding binding;
  double mean_edge = 1;
  std::vector<int> free_vertices;                  // blend-zone vertices
  std::vector<int> free_index;                     // #V -> index into free_vertices or -1
  std::vector<std::vector<Neighbour>> neighbours;  // cotangent weights, clamped positive
  double regulariser = 0;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver;
  std::unique_ptr<Untangler> untangler;

  void check() const;
  void factorise();
};

void PoseDeformer::Impl::check() const {
  const Eigen::Index nv = rest.rows();
  if (nv == 0 || F.rows() == 0) throw InvalidInput("calibration mesh has no vertices or triangles");
  if (F.minCoeff() < 0 || F.maxCoeff() >= nv) {
    throw InvalidInput("triangle vertex index out of range [0, " + std::to_string(nv - 1) + "]");
  }
  if (!rest.allFinite() || !rest_joints.allFinite()) {
    throw InvalidInput("calibration mesh or skeleton is not finite");
  }
  if (!(options.blend_width >= 0 && options.blend_width <= 0.5)) {
    throw InvalidInput("blend width " + std::to_string(options.blend_width) + " not in [0, 0.5]");
  }
  if (options.arap_iterations < 0 || !(options.max_joint_outside >= 0) ||
      !(options.overlap_area >= 0) || options.untangle_rounds < 0 ||
      options.untangle_iterations < 0) {
    throw InvalidInput(
        "pose deform options: iterations, rounds, joint tolerance and overlap area must be >= 0");
  }
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    if (!(orient2(rest.row(F(f, 0)), rest.row(F(f, 1)), rest.row(F(f, 2))) > 0)) {
      throw InvalidInput("calibration triangle " + std::to_string(f) +
                         " is not counter-clockwise (or degenerate)");
    }
  }
  for (int j = 1; j < kJointCount; ++j) {
    if (!((rest_joints.row(j) - rest_joints.row(kJointParent[j])).norm() > 1e-9)) {
      throw InvalidInput("bone '" + std::string(kJointNames[kJointParent[j]]) + "' -> '" +
                         std::string(kJointNames[j]) + "' has zero length");
    }
  }
  for (int j = 0; j < kJointCount; ++j) {
    const Vec2 p = rest_joints.row(j).transpose();
    double d = kInf;
    for (Eigen::Index f = 0; f < F.rows() && d > 0; ++f) {
      d = std::min(
          d, point_triangle_distance(p, rest.row(F(f, 0)), rest.row(F(f, 1)), rest.row(F(f, 2))));
    }
    if (d > options.max_joint_outside) {
      throw InvalidInput("joint '" + std::string(kJointNames[j]) + "' is " + pixels_text(d) +
                         " pixels outside the calibration shape");
    }
  }
}

void PoseDeformer::Impl::factorise() {
  const int nv = static_cast<int>(rest.rows());
  free_index.assign(nv, -1);
  free_vertices.clear();
  for (int v = 0; v < nv; ++v) {
    if (binding.rigid[v] == 0) {
      free_index[v] = static_cast<int>(free_vertices.size());
      free_vertices.push_back(v);
    }
  }
  if (free_vertices.empty() || options.arap_iterations == 0) return;
  // Cotangent weight of edge (a, b): half the cotangents of the angles facing it. Clamped to a
  // small positive value so that obtuse triangles keep the matrix positive definite.
  std::unordered_map<long long, double> edge;
  auto key = [nv](int a, int b) {
    return static_cast<long long>(std::min(a, b)) * nv + std::max(a, b);
  };
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    for (int k = 0; k < 3; ++k) {
      const int a = F(f, k), b = F(f, (k + 1) % 3), c = F(f, (k + 2) % 3);
      const Vec2 u = rest.row(a) - rest.row(c), w = rest.row(b) - rest.row(c);
      edge[key(a, b)] += 0.5 * u.dot(w) / std::abs(cross2(u, w));
    }
  }
  neighbours.assign(nv, {});
  double total = 0;
  for (const auto& [k, w0] : edge) {
    const int a = static_cast<int>(k / nv), b = static_cast<int>(k % nv);
    const double w = std::max(w0, 1e-2);
    neighbours[a].push_back({b, w});
    neighbours[b].push_back({a, w});
    total += 2 * w;
  }
  // A vanishing pull towards the skinned position keeps a blend zone without handles solvable.
  regulariser = 1e-9 * total / nv;
  std::vector<Eigen::Triplet<double>> entries;
  for (std::size_t i = 0; i < free_vertices.size(); ++i) {
    double diagonal = regulariser;
    for (const Neighbour& n : neighbours[free_vertices[i]]) {
      diagonal += n.weight;
      if (free_index[n.vertex] >= 0)
        entries.emplace_back(static_cast<int>(i), free_index[n.vertex], -n.weight);
    }
    entries.emplace_back(static_cast<int>(i), static_cast<int>(i), diagonal);
  }
  const int n = static_cast<int>(free_vertices.size());
  Eigen::SparseMatrix<double> L(n, n);
  L.setFromTriplets(entries.begin(), entries.end());
  solver.compute(L);
  if (solver.info() != Eigen::Success)
    throw SolverError("pose deformer: ARAP factorisation failed");
}

PoseDeformer::PoseDeformer(Points2 rest, Triangles F, const Joints2& rest_joints,
                           PoseDeformOptions options)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.rest = std::move(rest);
  m.F = std::move(F);
  m.rest_joints = rest_joints;
  m.options = options;
  m.check();
  m.binding = bind_skeleton(m.rest, m.F, m.rest_joints, m.options.blend_width);
  m.mean_edge = mean_edge_length(m.rest, m.F);
  m.factorise();
  m.untangler = std::make_unique<Untangler>(m.rest, m.F);
}

PoseDeformer::~PoseDeformer() = default;
PoseDeformer::PoseDeformer(PoseDeformer&&) noexcept = default;
PoseDeformer& PoseDeformer::operator=(PoseDeformer&&) noexcept = default;

const Eigen::VectorXi& PoseDeformer::triangle_parts() const { return impl_->binding.triangle_part; }
const Eigen::VectorXi& PoseDeformer::triangle_bones() const { return impl_->binding.triangle_bone; }
const Eigen::VectorXi& PoseDeformer::rigid_bone() const { return impl_->binding.rigid; }

PoseDeformation PoseDeformer::deform(
    const Joints2& posed_joints, const Eigen::Matrix<double, kJointCount, 1>& joint_depth) const {
  const Impl& m = *impl_;
  const SkeletonBinding& bind = m.binding;
  if (!posed_joints.allFinite() || !joint_depth.allFinite()) {
    throw InvalidInput("posed joints or joint depths are not finite");
  }
  std::array<BoneMap, kJointCount> map;
  bool all_identity = true;
  for (int j = 1; j < kJointCount; ++j) {
    const int p = kJointParent[j];
    const Vec2 a = m.rest_joints.row(p), b = m.rest_joints.row(j);
    const Vec2 a2 = posed_joints.row(p), b2 = posed_joints.row(j);
    const Vec2 d = b - a, d2 = b2 - a2;
    // A bone seen end-on has no direction; it keeps its rest one.
    const double angle = d2.squaredNorm() > 0 ? std::atan2(cross2(d, d2), d.dot(d2)) : 0.0;
    BoneMap& bm = map[j];
    bm.c = std::cos(angle);
    bm.s = std::sin(angle);
    const Vec2 mid = 0.5 * (a + b), mid2 = 0.5 * (a2 + b2);
    bm.t = mid2 - Vec2(bm.c * mid.x() - bm.s * mid.y(), bm.s * mid.x() + bm.c * mid.y());
    bm.identity = bm.c == 1 && bm.s == 0 && bm.t.x() == 0 && bm.t.y() == 0;
    all_identity = all_identity && bm.identity;
  }

  const int nv = static_cast<int>(m.rest.rows());
  PoseDeformation out;
  out.vertices.resize(nv, 2);
  for (int v = 0; v < nv; ++v) {
    const Vec2 p = m.rest.row(v).transpose();
    if (bind.rigid[v] > 0) {
      out.vertices.row(v) = map[bind.rigid[v]].apply(p).transpose();
    } else {
      const double w = bind.weight1[v];
      out.vertices.row(v) = (p + w * map[bind.bone1[v]].displacement(p) +
                             (1.0 - w) * map[bind.bone2[v]].displacement(p))
                                .transpose();
    }
  }

  if (!all_identity && !m.free_vertices.empty() && m.options.arap_iterations > 0) {
    const int n = static_cast<int>(m.free_vertices.size());
    std::vector<double> rc(nv), rs(nv);
    for (int v = 0; v < nv; ++v) {
      if (bind.rigid[v] > 0) rc[v] = map[bind.rigid[v]].c, rs[v] = map[bind.rigid[v]].s;
    }
    const Points2 skinned = out.vertices;
    Eigen::Matrix<double, Eigen::Dynamic, 2> rhs(n, 2);
    for (int it = 0; it < m.options.arap_iterations; ++it) {
      // Local step: the rotation best fitting each free vertex's one-ring (2D Procrustes).
      for (int v : m.free_vertices) {
        double sd = 0, sc = 0;
        for (const Neighbour& nb : m.neighbours[v]) {
          const Vec2 e = m.rest.row(nb.vertex) - m.rest.row(v);
          const Vec2 e2 = out.vertices.row(nb.vertex) - out.vertices.row(v);
          sd += nb.weight * e.dot(e2);
          sc += nb.weight * cross2(e, e2);
        }
        const double angle = std::atan2(sc, sd);
        rc[v] = std::cos(angle), rs[v] = std::sin(angle);
      }
      // Global step: sum_j w_ij (p_i - p_j) = sum_j w_ij (R_i + R_j) / 2 (r_i - r_j).
      for (int i = 0; i < n; ++i) {
        const int v = m.free_vertices[i];
        Vec2 b = m.regulariser * Vec2(skinned.row(v).transpose());
        for (const Neighbour& nb : m.neighbours[v]) {
          const int u = nb.vertex;
          const Vec2 e = m.rest.row(v) - m.rest.row(u);
          const double c = 0.5 * (rc[v] + rc[u]), s = 0.5 * (rs[v] + rs[u]);
          b += nb.weight * Vec2(c * e.x() - s * e.y(), s * e.x() + c * e.y());
          if (m.free_index[u] < 0) b += nb.weight * Vec2(out.vertices.row(u).transpose());
        }
        rhs.row(i) = b.transpose();
      }
      const Eigen::Matrix<double, Eigen::Dynamic, 2> x = m.solver.solve(rhs);
      if (m.solver.info() != Eigen::Success) throw SolverError("pose deformer: ARAP solve failed");
      for (int i = 0; i < n; ++i) out.vertices.row(m.free_vertices[i]) = x.row(i);
    }
  }

  out.inverted_before_untangle = count_inverted_triangles(out.vertices, m.F);
  out.rigid = bind.rigid;
  if (out.inverted_before_untangle > 0) {
    // A folded triangle turns with its dominant bone.
    std::array<double, kJointCount> bone_angle{};
    for (int j = 1; j < kJointCount; ++j) bone_angle[j] = std::atan2(map[j].s, map[j].c);
    Eigen::VectorXd fold_angle(m.F.rows());
    for (Eigen::Index f = 0; f < m.F.rows(); ++f) fold_angle[f] = bone_angle[bind.triangle_bone[f]];
    const UntangleResult untangled = m.untangler->untangle(
        out.vertices, fold_angle, {m.options.untangle_rounds, m.options.untangle_iterations});
    out.untangle_rounds = untangled.rounds;
    for (int v = 0; v < nv; ++v) {
      if (untangled.released[v] && bind.rigid[v] > 0) {
        out.rigid[v] = 0;
        ++out.released_vertices;
      }
    }
  }

  const Eigen::Index nf = m.F.rows();
  out.part = bind.triangle_part;
  out.depth.resize(nf);
  for (Eigen::Index f = 0; f < nf; ++f) {
    const int j = bind.triangle_bone[f];
    out.depth[f] = 0.5 * (joint_depth[j] + joint_depth[kJointParent[j]]);
    const int a = m.F(f, 0), b = m.F(f, 1), c = m.F(f, 2);
    if (!(orient2(out.vertices.row(a), out.vertices.row(b), out.vertices.row(c)) > 0)) {
      ++out.inverted;
      if (out.rigid[a] > 0 && out.rigid[a] == out.rigid[b] && out.rigid[a] == out.rigid[c]) {
        ++out.inverted_inside_part;
      }
    }
  }
  out.overlapping_parts =
      part_overlaps(out.vertices, m.F, out.part, 2.0 * m.mean_edge, m.options.overlap_area);
  return out;
}

}  // namespace morphkit
