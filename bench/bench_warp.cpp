// SPDX-License-Identifier: GPL-3.0-or-later
// WarpMorph: 512 x 512 frames of two 512 x 512 textures, without PNG encoding, on one thread.
// items_per_second = frames/s. MLS (rigid, similarity, affine) with 20 control points moved by
// up to 40 pixels, on the default grid (every 8 pixels), every 4 pixels and at every pixel
// (grid 1), with the per-node MLS coefficients precomputed once per morph ("precomputed") and
// recomputed every frame ("per frame"; WarpMorphOptions::precompute = false). At grid 1 the
// coefficients exceed the 64 MiB budget and are recomputed either way. Beier-Neely with 10
// segment pairs. The issue asks MLS with 20 points at 512 x 512 for at least 10 frames/s.
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>
#include <string>

#include "core/warp/warp_morph.h"

namespace {

using namespace morphkit;

constexpr int kSize = 512;

RgbaImage texture(int seed) {
  RgbaImage img(kSize, kSize);
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x)
      img.set(x, y,
              {static_cast<std::uint8_t>((x * 7 + seed * 31) % 256),
               static_cast<std::uint8_t>((y * 5 + x) % 256),
               static_cast<std::uint8_t>(128 + 100 * std::sin(0.05 * (x + y) + seed)), 255});
  return img;
}

void moved_controls(int rows, Points2& S, Points2& T) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(40, kSize - 40), d(-40, 40);
  S.resize(rows, 2), T.resize(rows, 2);
  for (int i = 0; i < rows; ++i) {
    S.row(i) << u(rng), u(rng);
    T.row(i) << S(i, 0) + d(rng), S(i, 1) + d(rng);
  }
}

void run(benchmark::State& state, const WarpMorphOptions& o, int rows, std::string label) {
  static const RgbaImage a = texture(1), b = texture(2);
  Points2 S, T;
  moved_controls(rows, S, T);
  const WarpMorph morph(a, b, S, T, o);
  if (o.method == WarpMethod::mls)
    label += morph.mls_precomputed() ? ", precomputed" : ", per frame";
  state.SetLabel(label);
  RgbaImage out;
  int i = 0;
  for (auto _ : state) {
    morph.render((i++ % 11) / 10.0 * 0.8 + 0.1, kSize, kSize, out);
    benchmark::DoNotOptimize(out.pixels.data());
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_WarpMls512(benchmark::State& state) {
  WarpMorphOptions o;
  o.method = WarpMethod::mls;
  o.mls.variant = static_cast<MlsVariant>(state.range(0));
  o.grid_step = static_cast<int>(state.range(1));
  o.precompute = state.range(2) != 0;
  run(state, o, 20,
      std::string(state.range(0) == 0   ? "affine"
                  : state.range(0) == 1 ? "similarity"
                                        : "rigid") +
          ", 20 points, grid " + std::to_string(o.grid_step));
}

void BM_WarpBeierNeely512(benchmark::State& state) {
  WarpMorphOptions o;
  o.method = WarpMethod::beier_neely;
  o.grid_step = static_cast<int>(state.range(0));
  run(state, o, 20, "10 segments, grid " + std::to_string(o.grid_step));
}

}  // namespace

BENCHMARK(BM_WarpMls512)
    ->Args({2, 8, 1})
    ->Args({2, 8, 0})
    ->Args({2, 4, 1})
    ->Args({2, 4, 0})
    ->Args({1, 8, 1})
    ->Args({0, 8, 1})
    ->Args({2, 1, 1})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_WarpBeierNeely512)->Arg(8)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();

BENCHMARK_MAIN();
