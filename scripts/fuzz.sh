#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Builds the libFuzzer targets of tests/fuzz/ with clang-14 in build-fuzz/ (MORPHKIT_FUZZ_BUILD_DIR;
# every library instrumented with -fsanitize=fuzzer-no-link,address,undefined), replays the seeds
# and regression inputs of testdata/fuzz/<target>/, then fuzzes each target for SECONDS (default
# 60) and prints the executions per target. Exit code 1 if any target crashed, leaked, hung or ran
# out of memory; the input is in build-fuzz/artifacts/ (add it to testdata/fuzz/<target>/ once
# fixed). Installs clang-14 and libfuzzer-14-dev when missing; the other packages come from
# scripts/setup.sh. FUZZ_TARGETS="fuzz_bvh fuzz_silhouette" runs only those.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
seconds="${1:-60}"
build="${MORPHKIT_FUZZ_BUILD_DIR:-build-fuzz}"

source scripts/apt-packages.sh
install_missing "for the fuzz targets" clang-14 libfuzzer-14-dev

mkdir -p "$build"
log="$build/fuzz-build.log"
if [[ ! -f "$build/CMakeCache.txt" ]]; then
  echo "fuzz: configuring $build/ (clang-14, -DMORPHKIT_FUZZ=ON)"
  if ! CXX=clang++-14 cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
      -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1" -DMORPHKIT_FUZZ=ON \
      -DMORPHKIT_BUILD_TESTS=OFF -DMORPHKIT_BUILD_BENCH=OFF >"$log" 2>&1; then
    tail -n 40 "$log"
    echo "fuzz: cmake configuration failed (full log: $log)" >&2
    exit 1
  fi
fi
start=$(date +%s)
echo "fuzz: building the targets in $build/ (log: $log)"
if ! cmake --build "$build" --target fuzz_targets -j"${MORPHKIT_FUZZ_JOBS:-2}" >"$log" 2>&1; then
  grep -E -A3 'error|Error' "$log" | head -n 60 || tail -n 40 "$log"
  echo "fuzz: build failed (full log: $log)" >&2
  exit 1
fi
echo "fuzz: build took $(($(date +%s) - start)) s"

targets=(${FUZZ_TARGETS:-fuzz_polygon_json fuzz_compatible_mesh_json fuzz_morph_frames_json
  fuzz_skeleton_csv fuzz_bvh fuzz_gp_model_json fuzz_gp_model_binary fuzz_silhouette
  fuzz_triangulation fuzz_calibration_skeleton_json fuzz_asf_amc fuzz_v3d fuzz_kinect_recording
  fuzz_kinect_joint_map_json})
max_len() {  # inputs large enough for an image or a model, small enough to stay fast
  case "$1" in
    fuzz_silhouette | fuzz_gp_model_json | fuzz_gp_model_binary | fuzz_skeleton_csv | fuzz_bvh)
      echo 65536
      ;;
    *) echo 16384 ;;
  esac
}
# A hang is a run over 10 s on one input; memory over 2 GB (or one allocation over 1 GB) is a
# finding too. Leak detection is on (libFuzzer's default with AddressSanitizer).
common=(-timeout=10 -rss_limit_mb=2048 -malloc_limit_mb=1024 -print_final_stats=1)
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
export TMPDIR="$PWD/$build/tmp"  # the targets that read files write their input there
rm -rf "$TMPDIR"
mkdir -p "$TMPDIR"
mkdir -p "$build/artifacts"
failed=0
results=()
for t in "${targets[@]}"; do
  exe="$build/fuzz/$t"
  seeds="testdata/fuzz/$t"
  corpus="$build/corpus/$t"
  mkdir -p "$corpus"
  # 1. Regression: every seed and every saved crash input, once.
  if compgen -G "$seeds/*" >/dev/null; then
    if ! "$exe" "${common[@]}" "$seeds"/* >"$build/$t.replay.log" 2>&1; then
      tail -n 30 "$build/$t.replay.log"
      echo "fuzz: $t: a seed or regression input fails (log: $build/$t.replay.log)" >&2
      failed=1
      results+=("$t replay-failed - -")
      continue
    fi
  fi
  # 2. Fuzzing; new inputs go to build-fuzz/corpus/<target>, testdata/fuzz is only read.
  echo "fuzz: $t for $seconds s"
  set +e
  "$exe" "${common[@]}" -max_total_time="$seconds" -max_len="$(max_len "$t")" \
    -artifact_prefix="$build/artifacts/$t-" "$corpus" "$seeds" >"$build/$t.log" 2>&1
  rc=$?
  set -e
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$build/$t.log" | tail -n 1)
  secs=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$build/$t.log" | tail -n 1)
  units=$(find "$corpus" -type f | wc -l)
  if ((rc != 0)); then
    failed=1
    grep -E 'ERROR|SUMMARY|==[0-9]+==|Test unit written|fuzz_triangulation:' "$build/$t.log" | head -n 12
    results+=("$t FAILED(rc=$rc) ${runs:--} ${secs:--} $units")
  else
    results+=("$t ok ${runs:--} ${secs:--} $units")
  fi
done
echo
printf '%-28s %-14s %12s %10s %8s\n' target result executions exec/s corpus
total=0
for r in "${results[@]}"; do
  read -r t res runs secs units <<<"$r"
  printf '%-28s %-14s %12s %10s %8s\n' "$t" "$res" "$runs" "$secs" "$units"
  [[ "$runs" =~ ^[0-9]+$ ]] && total=$((total + runs))
done
printf '%-28s %-14s %12s\n' total "" "$total"
if ((failed)); then
  echo "fuzz: FAILED (inputs in $build/artifacts/, logs in $build/<target>.log)" >&2
  exit 1
fi
echo "fuzz: every target ran ${seconds} s without a crash, leak, hang or out-of-memory"
