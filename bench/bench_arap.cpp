// SPDX-License-Identifier: GPL-3.0-or-later
// ArapInterpolator on a 32 by 32 grid (2048 triangles, 1089 vertices) bent through 270 degrees:
// the one-off factorisation, and frames per second after it (items_per_second = frames/s).
#include <benchmark/benchmark.h>

#include <cmath>

#include "core/interpolation/arap_interpolator.h"

namespace {

morphkit::CompatibleMesh bent_grid(int n) {
  morphkit::CompatibleMesh mesh;
  const int nv = (n + 1) * (n + 1);
  mesh.source.resize(nv, 2);
  mesh.target.resize(nv, 2);
  const double turn = 270.0 * 3.14159265358979323846 / 180.0;
  for (int j = 0; j <= n; ++j) {
    for (int i = 0; i <= n; ++i) {
      const double x = 10.0 * i / n, y = 1.0 * j / n;
      const double r = 2.5 - y, a = turn * x / 10.0 - 3.14159265358979323846 / 2;
      mesh.source.row(i + (n + 1) * j) << x, y;
      mesh.target.row(i + (n + 1) * j) << r * std::cos(a), r * std::sin(a);
    }
  }
  mesh.triangles.resize(2 * n * n, 3);
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      const int v = i + (n + 1) * j, q = 2 * (i + n * j);
      mesh.triangles.row(q) << v, v + 1, v + n + 2;
      mesh.triangles.row(q + 1) << v, v + n + 2, v + n + 1;
    }
  }
  mesh.num_input_vertices = 3;
  return mesh;
}

void BM_ArapFactorise(benchmark::State& state) {
  const morphkit::CompatibleMesh mesh = bent_grid(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    morphkit::ArapInterpolator arap(mesh);
    benchmark::DoNotOptimize(&arap);
  }
  state.counters["triangles"] = static_cast<double>(mesh.triangles.rows());
}

void BM_ArapFrame(benchmark::State& state) {
  const morphkit::CompatibleMesh mesh = bent_grid(static_cast<int>(state.range(0)));
  const morphkit::ArapInterpolator arap(mesh);
  morphkit::Points2 frame;
  double t = 0.0;
  for (auto _ : state) {
    t = t > 0.98 ? 0.01 : t + 0.0137;  // never exactly 0 or 1, which skip the solve
    arap.evaluate(t, frame);
    benchmark::DoNotOptimize(frame.data());
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["triangles"] = static_cast<double>(mesh.triangles.rows());
}

}  // namespace

BENCHMARK(BM_ArapFactorise)->Arg(32)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ArapFrame)->Arg(8)->Arg(32)->Arg(64)->Unit(benchmark::kMicrosecond);
BENCHMARK_MAIN();
