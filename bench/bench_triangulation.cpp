// SPDX-License-Identifier: GPL-3.0-or-later
// compatible_triangulation() on seeded random polygon pairs of 50 to 2000 vertices:
// "star" (random radii in [0.3, 1]) and "spiky" (alternating long spikes and deep notches).
// Counters: Steiner points added and the smallest angle over both meshes (degrees).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <exception>
#include <vector>

#include "core/triangulation/compatible_triangulation.h"
#include "core/triangulation/mesh_quality.h"

#include "bench/bench_random.h"

namespace {

using morphkit::bench::kPi;
using morphkit::bench::Random;

// Star-shaped around the origin with strictly increasing angles, hence simple and
// counter-clockwise.
morphkit::Points2 star_polygon(int n, std::uint64_t seed, bool spiky) {
  Random random(seed);
  morphkit::Points2 P(n, 2);
  const double step = 2.0 * kPi / n;
  for (int i = 0; i < n; ++i) {
    const double angle = step * (i + random.uniform(-0.35, 0.35));
    double radius = random.uniform(0.3, 1.0);
    if (spiky) radius = i % 2 == 0 ? random.uniform(0.85, 1.0) : random.uniform(0.1, 0.25);
    P(i, 0) = radius * std::cos(angle);
    P(i, 1) = radius * std::sin(angle);
  }
  return P;
}

void run(benchmark::State& state, bool spiky) {
  const int n = static_cast<int>(state.range(0));
  const morphkit::Points2 P = star_polygon(n, 1000 + n, spiky);
  const morphkit::Points2 Q = star_polygon(n, 2000 + n, spiky);
  morphkit::CompatibleMesh mesh;
  for (auto _ : state) {
    try {
      mesh = morphkit::compatible_triangulation(P, Q);
    } catch (const std::exception& e) {  // a failed size is reported in the table, not fatal
      state.SkipWithError(e.what());
      return;
    }
    benchmark::DoNotOptimize(mesh.triangles.data());
  }
  const morphkit::MeshQuality quality = morphkit::mesh_quality(mesh);
  state.counters["steiner"] = quality.steiner_points;
  state.counters["min_angle"] = std::min(quality.source.min_angle, quality.target.min_angle);
}

void BM_star(benchmark::State& state) { run(state, false); }
void BM_spiky(benchmark::State& state) { run(state, true); }

void sizes(benchmark::internal::Benchmark* b) {
  for (int n : {50, 100, 200, 500, 1000, 2000}) b->Arg(n);
  b->Unit(benchmark::kMillisecond);
}

}  // namespace

BENCHMARK(BM_star)->Apply(sizes);
BENCHMARK(BM_spiky)->Apply(sizes);

BENCHMARK_MAIN();
