// SPDX-License-Identifier: GPL-3.0-or-later
// MorphRenderer: textured 1024 x 1024 frames (two 512 x 512 textures, a 32 x 32 grid of 2048
// triangles filling most of the picture, morphing to a turned and stretched copy), without PNG
// encoding. items_per_second = frames/s, on one thread and on 2 threads (parallel_frames);
// BM_RenderFlat1024 is the coverage alone (one flat colour).
// PNG writing is measured by the tool: morph-render ... -vv prints frames/s with PNG encoding.
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "core/render/morph_renderer.h"
#include "core/render/parallel_frames.h"

namespace {

using namespace morphkit;

constexpr int kSize = 1024, kCells = 32;

struct Scene {
  Triangles F;
  Points2 source, target;
  RgbaImage texture_a, texture_b;
};

RgbaImage texture(int n, int seed) {
  RgbaImage img(n, n);
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x)
      img.set(x, y,
              {static_cast<std::uint8_t>((x * 3 + seed * 40) & 255),
               static_cast<std::uint8_t>((y * 5 + x) & 255),
               static_cast<std::uint8_t>(128 + 100 * std::sin(0.05 * (x + y) + seed)), 255});
  return img;
}

// Source: a square grid over the 512-pixel texture frame; target: turned by 60 degrees and
// stretched 1.3 x along x, then halved, about the centre (inside the same texture frame).
Scene scene() {
  Scene s;
  const int n = kCells, nv = (n + 1) * (n + 1);
  s.source.resize(nv, 2), s.target.resize(nv, 2);
  const double c = std::cos(1.05), si = std::sin(1.05);
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      const double x = 511.0 * i / n, y = 511.0 * j / n, u = 1.3 * (x - 255.5), v = y - 255.5;
      s.source.row(i + (n + 1) * j) << x, y;
      s.target.row(i + (n + 1) * j) << 255.5 + 0.5 * (c * u - si * v),
          255.5 + 0.5 * (si * u + c * v);
    }
  s.F.resize(2 * n * n, 3);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const int v = i + (n + 1) * j, q = 2 * (i + n * j);
      s.F.row(q) << v, v + 1, v + n + 2;
      s.F.row(q + 1) << v, v + n + 2, v + n + 1;
    }
  s.texture_a = texture(512, 1), s.texture_b = texture(512, 2);
  return s;
}

RenderOptions options(const Scene& s) {
  RenderOptions o;
  o.width = o.height = kSize;
  o.view = fit_view_box({&s.source, &s.target}, kSize, kSize, 0.02);
  o.fill = Fill::texture, o.source_image = &s.texture_a, o.target_image = &s.texture_b;
  return o;
}

void BM_RenderTextured1024(benchmark::State& state) {
  const Scene s = scene();
  const MorphRenderer r(s.F, s.source, s.target, {}, options(s));
  CoverageCanvas canvas(kSize, kSize);
  RgbaImage out;
  double t = 0.0;
  for (auto _ : state) {
    t = t > 0.98 ? 0.01 : t + 0.0137;
    const Points2 frame = (1 - t) * s.source + t * s.target;
    r.render(frame, t, {}, out, canvas);
    benchmark::DoNotOptimize(out.pixels.data());
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["triangles"] = static_cast<double>(s.F.rows());
}

// The same frames filled with one colour: the cost of coverage alone.
void BM_RenderFlat1024(benchmark::State& state) {
  const Scene s = scene();
  RenderOptions o = options(s);
  o.fill = Fill::flat;
  const MorphRenderer r(s.F, s.source, s.target, {}, o);
  CoverageCanvas canvas(kSize, kSize);
  RgbaImage out;
  double t = 0.0;
  for (auto _ : state) {
    t = t > 0.98 ? 0.01 : t + 0.0137;
    r.render((1 - t) * s.source + t * s.target, t, {}, out, canvas);
    benchmark::DoNotOptimize(out.pixels.data());
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_RenderTextured1024Threads(benchmark::State& state) {
  const int threads = static_cast<int>(state.range(0)), batch = 16;
  const Scene s = scene();
  const MorphRenderer r(s.F, s.source, s.target, {}, options(s));
  std::vector<CoverageCanvas> canvases(threads, CoverageCanvas(kSize, kSize));
  std::vector<RgbaImage> out(threads);
  for (auto _ : state) {
    parallel_frames(batch, threads, [&](int i, int w) {
      const double t = (i + 0.5) / batch;
      r.render((1 - t) * s.source + t * s.target, t, {}, out[w], canvases[w]);
    });
    benchmark::DoNotOptimize(out[0].pixels.data());
  }
  state.SetItemsProcessed(state.iterations() * batch);
}

}  // namespace

BENCHMARK(BM_RenderTextured1024)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_RenderFlat1024)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_RenderTextured1024Threads)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_MAIN();
