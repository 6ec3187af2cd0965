// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/triangulation/mesh_quality.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "core/errors.h"
#include "core/geometry/degenerate_triangles.h"
#include "core/geometry/pi.h"
#include "core/geometry/triangle_angles.h"

namespace morphkit {
namespace {

// Slack on the "at or below" thresholds so that an exact 10-degree angle counts despite rounding.
constexpr double kThresholdSlack = 1e-9;

void check_indices(const Triangles& F, Eigen::Index nv, const char* what) {
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    for (int k = 0; k < 3; ++k) {
      if (F(f, k) < 0 || F(f, k) >= nv) {
        throw InvalidInput(std::string(what) + ": triangle " + std::to_string(f) +
                           " has vertex index " + std::to_string(F(f, k)) + " out of range [0, " +
                           std::to_string(nv) + ")");
      }
    }
  }
}

}  // namespace

AngleStats angle_stats(const Points2& V, const Triangles& F) {
  check_indices(F, V.rows(), "angle_stats");
  AngleStats s;
  if (F.rows() == 0) return s;
  s.min_angle = 180.0;
  double sum = 0.0;
  long long le10 = 0;
  long long le15 = 0;
  long long le20 = 0;
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    const std::array<double, 3> corners =
        triangle_angles(V.row(F(f, 0)), V.row(F(f, 1)), V.row(F(f, 2)));
    for (int k = 0; k < 3; ++k) {
      const double angle = corners[k] * (180.0 / kPi);
      s.min_angle = std::min(s.min_angle, angle);
      sum += angle;
      le10 += angle <= 10.0 + kThresholdSlack;
      le15 += angle <= 15.0 + kThresholdSlack;
      le20 += angle <= 20.0 + kThresholdSlack;
    }
  }
  const double count = 3.0 * static_cast<double>(F.rows());
  s.mean_angle = sum / count;
  s.pct_le_10 = 100.0 * static_cast<double>(le10) / count;
  s.pct_le_15 = 100.0 * static_cast<double>(le15) / count;
  s.pct_le_20 = 100.0 * static_cast<double>(le20) / count;
  s.degenerate_triangles = static_cast<int>(degenerate_triangles(V, F).size());
  return s;
}

MeshQuality mesh_quality(const CompatibleMesh& mesh) {
  if (mesh.source.rows() != mesh.target.rows()) {
    throw InvalidInput("mesh_quality: source has " + std::to_string(mesh.source.rows()) +
                       " vertices but target has " + std::to_string(mesh.target.rows()));
  }
  const Triangles& F = mesh.triangles;
  MeshQuality q;
  q.vertices = static_cast<int>(mesh.source.rows());
  q.steiner_points = q.vertices - mesh.num_input_vertices;
  q.triangles = static_cast<int>(F.rows());
  q.source = angle_stats(mesh.source, F);
  q.target = angle_stats(mesh.target, F);
  if (F.rows() == 0) return q;
  double total = 0.0;
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    double e_f = 0.0;
    for (int k = 0; k < 3; ++k) {
      const int a = F(f, k);
      const int b = F(f, (k + 1) % 3);
      const double lu = (mesh.source.row(a) - mesh.source.row(b)).norm();
      const double lv = (mesh.target.row(a) - mesh.target.row(b)).norm();
      if (!(lu > 0.0)) {
        throw InvalidInput("mesh_quality: edge " + std::to_string(a) + "-" + std::to_string(b) +
                           " of triangle " + std::to_string(f) + " has zero length in the source");
      }
      e_f += std::abs(lu - lv) / lu;
    }
    total += e_f / 3.0;
  }
  q.mean_edge_deformation = total / static_cast<double>(F.rows());
  return q;
}

}  // namespace morphkit
