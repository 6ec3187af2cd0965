// SPDX-License-Identifier: GPL-3.0-or-later
// A pair with 2 holes and 200 vertices on every loop (issue 22): wavy ellipses, the holes side by
// side in the source and one above the other in the target (the large pair of
// scripts/eval-holes.sh, drawn here with the bench's own random sequence). Triangulated by
// compatible_triangulation_with_holes(), then refined by refine_compatible_mesh() (defaults: 20
// degrees). Counters: vertices, Steiner points and the smallest angle over both meshes (degrees).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <exception>

#include "bench/bench_random.h"
#include "bench/bench_refine.h"
#include "core/refinement/compatible_refinement.h"
#include "core/triangulation/compatible_triangulation_with_holes.h"
#include "core/triangulation/mesh_quality.h"

namespace {

using morphkit::bench::kPi;
using morphkit::bench::Random;

constexpr int kLoopVertices = 200;

// n points on an ellipse with a 5-lobed wave of 5% and 1% noise; clockwise when cw.
morphkit::Points2 wavy(double cx, double cy, double rx, double ry, std::uint64_t seed, bool cw) {
  Random random(seed);
  morphkit::Points2 P(kLoopVertices, 2);
  for (int k = 0; k < kLoopVertices; ++k) {
    const double t = 2.0 * kPi * k / kLoopVertices;
    const double f = 1.0 + 0.05 * std::sin(5.0 * t) + 0.01 * random.uniform(-1.0, 1.0);
    const int row = cw ? kLoopVertices - 1 - k : k;
    P(row, 0) = cx + rx * f * std::cos(t);
    P(row, 1) = cy + ry * f * std::sin(t);
  }
  return P;
}

morphkit::PolygonWithHoles source() {
  return {wavy(0, 0, 1.0, 1.0, 1, false),
          {wavy(-0.45, 0, 0.25, 0.25, 2, true), wavy(0.45, 0, 0.25, 0.25, 3, true)}};
}

morphkit::PolygonWithHoles target() {
  return {wavy(0, 0, 1.3, 0.8, 4, false),
          {wavy(0, 0.35, 0.3, 0.2, 5, true), wavy(0, -0.35, 0.3, 0.2, 6, true)}};
}

void report(benchmark::State& state, const morphkit::CompatibleMesh& mesh) {
  const morphkit::MeshQuality quality = morphkit::mesh_quality(mesh);
  state.counters["vertices"] = static_cast<double>(mesh.source.rows());
  state.counters["steiner"] = quality.steiner_points;
  state.counters["min_angle"] = std::min(quality.source.min_angle, quality.target.min_angle);
}

void BM_two_holes_triangulate(benchmark::State& state) {
  const morphkit::PolygonWithHoles P = source(), Q = target();
  morphkit::CompatibleMesh mesh;
  for (auto _ : state) {
    try {
      mesh = morphkit::compatible_triangulation_with_holes(P, Q);
    } catch (const std::exception& e) {
      state.SkipWithError(e.what());
      return;
    }
    benchmark::DoNotOptimize(mesh.triangles.data());
  }
  report(state, mesh);
}

void BM_two_holes_refine(benchmark::State& state) {
  const morphkit::CompatibleMesh mesh =
      morphkit::compatible_triangulation_with_holes(source(), target());
  morphkit::CompatibleRefinementResult result;
  if (!morphkit::bench::refine_each_iteration(state, mesh, &result)) return;
  report(state, result.mesh);
  state.counters["target_met"] = result.target_met ? 1 : 0;
}

}  // namespace

BENCHMARK(BM_two_holes_triangulate)->Unit(benchmark::kMillisecond);
// One refinement takes about a minute: a single iteration.
BENCHMARK(BM_two_holes_refine)->Unit(benchmark::kMillisecond)->Iterations(1);

BENCHMARK_MAIN();
