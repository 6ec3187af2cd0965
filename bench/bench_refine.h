// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The timed loop the refinement benchmarks share.
#include <benchmark/benchmark.h>

#include <exception>

#include "core/refinement/compatible_refinement.h"

namespace morphkit::bench {

/// Runs refine_compatible_mesh(mesh) (default options) once per benchmark iteration into
/// *result. @return false after marking the benchmark skipped if it throws.
inline bool refine_each_iteration(benchmark::State& state, const CompatibleMesh& mesh,
                                  CompatibleRefinementResult* result) {
  for (auto _ : state) {
    try {
      *result = refine_compatible_mesh(mesh);
    } catch (const std::exception& e) {
      state.SkipWithError(e.what());
      return false;
    }
    benchmark::DoNotOptimize(result->mesh.source.data());
  }
  return true;
}

}  // namespace morphkit::bench
