// SPDX-License-Identifier: GPL-3.0-or-later
// PoseDeformer on the test calibration figure (tests/core/deform/deform_test_support.h: a capsule
// silhouette in a 256 x 256 frame, meshed on a grid of 3 pixels, 1884 triangles): the one-off
// binding and factorisation, and deform() calls per second for the 50 seeded random poses of
// the tests (skinning, ARAP, untangling and overlap detection; items_per_second = poses/s).
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "core/deform/pose_deformer.h"
#include "tests/core/deform/deform_test_support.h"

namespace {

using namespace morphkit;

test::GridMesh figure_mesh() {
  const Joints2 joints = test::calibration_joints();
  return test::grid_mesh(render_capsule_silhouette(joints, test::kFrame, test::kFrame), 3);
}

void BM_PoseDeformerSetup(benchmark::State& state) {
  const test::GridMesh mesh = figure_mesh();
  for (auto _ : state) {
    benchmark::DoNotOptimize(PoseDeformer(mesh.V, mesh.F, test::calibration_joints()));
  }
  state.counters["triangles"] = static_cast<double>(mesh.F.rows());
}
BENCHMARK(BM_PoseDeformerSetup)->Unit(benchmark::kMillisecond);

void BM_PoseDeform(benchmark::State& state) {
  const test::GridMesh mesh = figure_mesh();
  const Joints2 rest = test::calibration_joints();
  const PoseDeformer deformer(mesh.V, mesh.F, rest);
  std::mt19937 rng(20261212);
  std::vector<test::RandomPose> poses;
  for (int i = 0; i < 50; ++i) poses.push_back(test::random_pose(rng, rest));
  std::size_t i = 0;
  int inverted = 0;
  for (auto _ : state) {
    const test::RandomPose& p = poses[i++ % poses.size()];
    const PoseDeformation d = deformer.deform(p.joints, p.depth);
    inverted += d.inverted;
    benchmark::DoNotOptimize(d.vertices.data());
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["triangles"] = static_cast<double>(mesh.F.rows());
  state.counters["inverted_total"] = inverted;
}
BENCHMARK(BM_PoseDeform)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
