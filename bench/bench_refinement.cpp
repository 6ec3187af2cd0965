// SPDX-License-Identifier: GPL-3.0-or-later
// refine_compatible_mesh() on compatible triangulations of seeded random star-shaped polygon
// pairs of 50 to 400 vertices (the figure: a 200-vertex pair under 1 s).
// Counters: Steiner points before and after, the smallest angle of each mesh after refinement,
// and whether both meshes reached min(20 degrees, corner limit).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <exception>

#include "core/refinement/compatible_refinement.h"
#include "core/triangulation/compatible_triangulation.h"
#include "core/triangulation/mesh_quality.h"

#include "bench/bench_random.h"
#include "bench/bench_refine.h"

namespace {

using morphkit::bench::kPi;
using morphkit::bench::Random;

// Star-shaped around the origin with strictly increasing angles, hence simple and
// counter-clockwise; radii vary smoothly so that the pair looks like two blobs.
morphkit::Points2 blob(int n, std::uint64_t seed) {
  Random random(seed);
  const double a1 = random.uniform(0.1, 0.3), a2 = random.uniform(0.05, 0.2);
  const double p1 = random.uniform(0, 2 * kPi), p2 = random.uniform(0, 2 * kPi);
  morphkit::Points2 P(n, 2);
  for (int i = 0; i < n; ++i) {
    const double t = 2.0 * kPi * i / n;
    const double r = 1.0 + a1 * std::sin(2 * t + p1) + a2 * std::sin(3 * t + p2);
    P(i, 0) = r * std::cos(t);
    P(i, 1) = r * std::sin(t);
  }
  return P;
}

void refine(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const morphkit::CompatibleMesh mesh =
      morphkit::compatible_triangulation(blob(n, 1000 + n), blob(n, 2000 + n));
  morphkit::CompatibleRefinementResult result;
  if (!morphkit::bench::refine_each_iteration(state, mesh, &result)) return;
  const morphkit::MeshQuality before = morphkit::mesh_quality(mesh);
  const morphkit::MeshQuality after = morphkit::mesh_quality(result.mesh);
  state.counters["steiner_before"] = before.steiner_points;
  state.counters["steiner_after"] = after.steiner_points;
  state.counters["min_src"] = after.source.min_angle;
  state.counters["min_tgt"] = after.target.min_angle;
  state.counters["reached"] = result.target_met ? 1 : 0;
}

}  // namespace

BENCHMARK(refine)->Arg(50)->Arg(100)->Arg(200)->Arg(400)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
