#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Builds and runs the benchmarks in bench/ and prints their table (time per compatible
# triangulation, Steiner points, smallest angle). Extra arguments go to Google Benchmark,
# e.g. scripts/bench.sh --benchmark_filter=star.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
scripts/setup.sh
build="${MORPHKIT_BUILD_DIR:-build}"
if [[ ! -x "$build/bench/bench_triangulation" ]]; then
  echo "bench: $build/bench/bench_triangulation was not built (is libbenchmark-dev installed?)" >&2
  exit 1
fi
"$build/bench/bench_triangulation" --benchmark_counters_tabular=true "$@"
