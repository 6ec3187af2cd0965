#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Builds and runs every benchmark in bench/ (tool start-up, compatible triangulation, refinement,
# ARAP frames, posture training) and prints their tables. BENCH=triangulation runs one
# (BENCH=startup the start-up one); extra arguments go to Google Benchmark, e.g.
# BENCH=triangulation scripts/bench.sh --benchmark_filter=star.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
scripts/setup.sh
build="${MORPHKIT_BUILD_DIR:-build}"
# BENCH=startup: every tool's start-up time, memory and shared libraries (bench/startup.py).
if [[ -z "${BENCH:-}" || "$BENCH" == startup ]]; then
  echo "== startup"
  python3 bench/startup.py
  [[ -z "${BENCH:-}" ]] || exit 0
fi
shopt -s nullglob
benches=("$build"/bench/bench_*)
if ((${#benches[@]} == 0)); then
  echo "bench: no benchmark in $build/bench/ was built (is libbenchmark-dev installed?)" >&2
  exit 1
fi
# BENCH=name runs one of them (triangulation, refinement, arap, posture); default all.
for b in "${benches[@]}"; do
  [[ -x "$b" ]] || continue
  if [[ -n "${BENCH:-}" && "$(basename "$b")" != "bench_${BENCH}" ]]; then continue; fi
  echo "== $(basename "$b")"
  "$b" --benchmark_counters_tabular=true "$@"
done
