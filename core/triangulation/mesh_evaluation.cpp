// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/triangulation/mesh_evaluation.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <string>
#include <utility>

#include "core/errors.h"
#include "core/geometry/pi.h"
#include "core/geometry/vec2.h"
#include "core/triangulation/mesh_loops.h"

namespace morphkit {
namespace {

// Fixed histogram ranges keep histograms of different meshes comparable bin by bin.
constexpr double kAreaRatioRange = 4.0;

Vec2 at(const Points2& V, int i) { return V.row(i).transpose(); }

double corner(const Vec2& a, const Vec2& b, const Vec2& c) {
  return angle_between(b - a, c - a) * kDegrees;
}

// Nearest-rank percentile of sorted values.
double percentile(const std::vector<double>& sorted, double p) {
  if (sorted.empty()) return 0.0;
  const auto rank =
      static_cast<std::size_t>(std::ceil(p / 100.0 * static_cast<double>(sorted.size())));
  return sorted[std::clamp<std::size_t>(rank, 1, sorted.size()) - 1];
}

Distribution distribution(std::vector<double> values, int bins, double range) {
  Distribution d;
  d.counts.assign(bins, 0);
  d.bin_width = range / bins;
  if (values.empty()) return d;
  std::sort(values.begin(), values.end());
  d.min = values.front();
  d.max = values.back();
  d.mean = std::accumulate(values.begin(), values.end(), 0.0) / static_cast<double>(values.size());
  d.p50 = percentile(values, 50);
  d.p90 = percentile(values, 90);
  d.p99 = percentile(values, 99);
  for (const double v : values) {
    const int bin = static_cast<int>(std::floor(v / d.bin_width));
    ++d.counts[std::clamp(bin, 0, bins - 1)];
  }
  return d;
}

// Boundary interior angle = sum of the triangle corners at the vertex (the triangles fill it).
double corner_limit(const Points2& V, const CompatibleMesh& mesh) {
  std::vector<double> sum(V.rows(), 0.0);
  const Triangles& F = mesh.triangles;
  for (Eigen::Index f = 0; f < F.rows(); ++f)
    for (int k = 0; k < 3; ++k)
      sum[F(f, k)] += corner(at(V, F(f, k)), at(V, F(f, (k + 1) % 3)), at(V, F(f, (k + 2) % 3)));
  double limit = 180.0;
  for (const auto& loop : mesh_loops(mesh))
    for (const int v : loop) limit = std::min(limit, sum[v]);
  return limit;
}

// 95th percentile over the interior edges of max(area) / min(area) of the two triangles on it.
double adjacent_area_ratio_p95(const Points2& V, const Triangles& F) {
  std::map<std::pair<int, int>, int> first;  // undirected edge -> the first triangle seen on it
  std::vector<double> ratios;
  const auto area = [&](int f) {
    return std::abs(orient2(at(V, F(f, 0)), at(V, F(f, 1)), at(V, F(f, 2))));
  };
  for (int f = 0; f < static_cast<int>(F.rows()); ++f) {
    for (int k = 0; k < 3; ++k) {
      const int a = F(f, k), b = F(f, (k + 1) % 3);
      const auto [it, fresh] = first.emplace(std::minmax(a, b), f);
      if (fresh) continue;
      const double x = area(f), y = area(it->second);
      const double lo = std::min(x, y), hi = std::max(x, y);
      if (lo > 0.0) ratios.push_back(hi / lo);
    }
  }
  std::sort(ratios.begin(), ratios.end());
  return percentile(ratios, 95);
}

}  // namespace

MeshEvaluation evaluate_mesh(const CompatibleMesh& mesh, const MeshEvaluationOptions& options) {
  if (options.histogram_bins < 1) throw InvalidInput("evaluate_mesh: histogram_bins must be >= 1");
  if (!(options.histogram_max > 0.0))
    throw InvalidInput("evaluate_mesh: histogram_max must be > 0");
  const MeshQuality q = mesh_quality(mesh);  // checks counts and indices
  for (const auto& loop : mesh_loops(mesh))
    for (const int v : loop)
      if (v < 0 || v >= mesh.source.rows())
        throw InvalidInput("evaluate_mesh: boundary index " + std::to_string(v) + " out of range");
  MeshEvaluation e;
  e.vertices = q.vertices;
  e.steiner_points = q.steiner_points;
  e.triangles = q.triangles;
  for (const auto& loop : mesh_loops(mesh))
    for (const int v : loop) e.boundary_steiner_points += v >= mesh.num_input_vertices;
  e.source = {q.source, corner_limit(mesh.source, mesh),
              adjacent_area_ratio_p95(mesh.source, mesh.triangles)};
  e.target = {q.target, corner_limit(mesh.target, mesh),
              adjacent_area_ratio_p95(mesh.target, mesh.triangles)};

  const Triangles& F = mesh.triangles;
  const auto area = [&](const Points2& V, Eigen::Index f) {
    return orient2(at(V, F(f, 0)), at(V, F(f, 1)), at(V, F(f, 2)));
  };
  double total_s = 0.0, total_t = 0.0;
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    total_s += area(mesh.source, f);
    total_t += area(mesh.target, f);
  }
  std::vector<double> ratios, changes;
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    double e_f = 0.0;
    for (int k = 0; k < 3; ++k) {
      const int a = F(f, k), b = F(f, (k + 1) % 3), c = F(f, (k + 2) % 3);
      const double lu = (at(mesh.source, a) - at(mesh.source, b)).norm();
      const double lv = (at(mesh.target, a) - at(mesh.target, b)).norm();
      e_f += std::abs(lu - lv) / lu;  // eq. 3.7; lu > 0 was checked by mesh_quality()
      changes.push_back(
          std::abs(corner(at(mesh.target, a), at(mesh.target, b), at(mesh.target, c)) -
                   corner(at(mesh.source, a), at(mesh.source, b), at(mesh.source, c))));
    }
    e.edge_deformation.push_back(e_f / 3.0);  // eq. 3.8
    if (total_s != 0.0 && total_t != 0.0 && area(mesh.source, f) != 0.0)
      ratios.push_back((area(mesh.target, f) / area(mesh.source, f)) / (total_t / total_s));
  }
  e.edge_deformation_stats =
      distribution(e.edge_deformation, options.histogram_bins, options.histogram_max);
  e.area_ratio = distribution(ratios, options.histogram_bins, kAreaRatioRange);
  e.angle_change = distribution(changes, options.histogram_bins, 180.0);
  return e;
}

}  // namespace morphkit
