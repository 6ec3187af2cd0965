// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/deform/skeleton_binding.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "core/deform/body_part.h"
#include "core/errors.h"
#include "core/geometry/closest_point_on_segment.h"
#include "core/geometry/mean_edge_length.h"
#include "core/geometry/smoothstep.h"
#include "core/geometry/triangle_grid.h"

namespace morphkit {
namespace {

// The joint shared by bones k and m (each bone j = parent(j) -> j), or -1.
int shared_joint(int k, int m) {
  const int pk = kJointParent[k], pm = kJointParent[m];
  if (pk == pm) return pk;
  if (pk == m) return m;
  if (pm == k) return k;
  return -1;
}

}  // namespace

SkeletonBinding bind_skeleton(const Points2& rest, const Triangles& F, const Joints2& joints,
                              double blend_width) {
  const int nv = static_cast<int>(rest.rows());
  if (nv == 0 || F.rows() == 0) throw InvalidInput("bind_skeleton: no vertices or triangles");
  if (F.minCoeff() < 0 || F.maxCoeff() >= nv) {
    throw InvalidInput("bind_skeleton: triangle vertex index out of range");
  }
  if (!rest.allFinite() || !joints.allFinite()) {
    throw InvalidInput("bind_skeleton: mesh or skeleton is not finite");
  }
  if (!(blend_width >= 0 && blend_width <= 0.5)) {
    throw InvalidInput("bind_skeleton: blend width not in [0, 0.5]");
  }
  const double mean_edge = mean_edge_length(rest, F);
  // Samples half an edge apart catch any background gap the mesh itself resolves.
  const double step = 0.5 * mean_edge, tol = 0.25 * step;
  const TriangleGrid grid(rest, F, 2.0 * mean_edge);
  auto visible = [&](const Vec2& p, const Vec2& q) {
    const int n = static_cast<int>(std::ceil((q - p).norm() / step));
    for (int i = 1; i <= n; ++i) {
      if (!grid.near_mesh(p + (static_cast<double>(i) / n) * (q - p), tol)) return false;
    }
    return true;
  };
  std::array<double, kJointCount> length{};
  double longest = 0;
  for (int j = 1; j < kJointCount; ++j) {
    length[j] = (joints.row(j) - joints.row(kJointParent[j])).norm();
    longest = std::max(longest, length[j]);
  }
  const double reach = blend_width * longest;

  SkeletonBinding b;
  b.bone1.resize(nv), b.bone2.resize(nv), b.weight1.resize(nv), b.rigid.resize(nv);
  for (int v = 0; v < nv; ++v) {
    const Vec2 p = rest.row(v).transpose();
    std::array<double, kJointCount> dist{};
    std::array<Vec2, kJointCount> closest;
    std::array<int, kJointCount - 1> order{};
    for (int j = 1; j < kJointCount; ++j) {
      closest[j] = closest_point_on_segment(p, joints.row(kJointParent[j]), joints.row(j));
      dist[j] = (p - closest[j]).norm();
      order[j - 1] = j;
    }
    std::stable_sort(order.begin(), order.end(), [&](int a, int c) { return dist[a] < dist[c]; });
    int k = -1, m = -1;
    for (int j : order) {
      if (k >= 0 && dist[j] > dist[k] + reach) break;
      if (!visible(p, closest[j])) continue;
      if (k < 0) {
        k = j;
      } else {
        m = j;
        break;
      }
    }
    if (k < 0) k = order[0];  // no bone seen (a joint off the mesh): plain Euclidean
    b.bone1[v] = b.bone2[v] = k;
    b.weight1[v] = 1;
    b.rigid[v] = k;
    if (m < 0) continue;
    const double w = blend_width * std::min(length[k], length[m]);
    if (!(w > 0)) continue;
    double s = dist[m] - dist[k];
    const int J = shared_joint(k, m);
    if (J >= 0) {
      auto away = [&](int bone) {
        const int other = bone == J ? kJointParent[bone] : bone;
        return Vec2((joints.row(other) - joints.row(J)).normalized().transpose());
      };
      const Vec2 n = away(k) - away(m);
      if (n.norm() > 1e-6) s = (p - Vec2(joints.row(J).transpose())).dot(n.normalized());
    }
    const double wk = smoothstep((s + w) / (2.0 * w));
    if (wk >= 1) continue;
    if (wk <= 0) {
      b.bone1[v] = b.bone2[v] = b.rigid[v] = m;
      continue;
    }
    b.bone2[v] = m;
    b.weight1[v] = wk;
    b.rigid[v] = 0;
  }

  b.triangle_bone.resize(F.rows());
  b.triangle_part.resize(F.rows());
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    std::array<double, kJointCount> sum{};
    for (int c = 0; c < 3; ++c) {
      const int v = F(f, c);
      sum[b.bone1[v]] += b.weight1[v];
      sum[b.bone2[v]] += 1.0 - b.weight1[v];
    }
    int best = 1;
    for (int j = 2; j < kJointCount; ++j)
      if (sum[j] > sum[best]) best = j;
    b.triangle_bone[f] = best;
    b.triangle_part[f] = body_part_of_bone(best);
  }
  return b;
}

}  // namespace morphkit
