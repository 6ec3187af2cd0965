#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# The whole test suite (unit and CLI tests) built with AddressSanitizer and
# UndefinedBehaviorSanitizer in build-asan/ (MORPHKIT_ASAN_BUILD_DIR), then run with ctest.
# Any sanitizer report aborts the process under test, so that test fails. Needs the Debian
# packages of scripts/setup.sh (.ci/run runs that first). Extra arguments go to ctest.
# MORPHKIT_SANITIZE_JOBS (default 2) sets the build and ctest parallelism.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
build="${MORPHKIT_ASAN_BUILD_DIR:-build-asan}"
jobs="${MORPHKIT_SANITIZE_JOBS:-2}"
start=$(date +%s)

mkdir -p "$build"
log="$build/sanitize.log"
if [[ ! -f "$build/CMakeCache.txt" ]]; then
  echo "sanitize: configuring $build/ (-fsanitize=address,undefined)"
  # -O1 keeps the instrumented CGAL and Eigen code fast enough; -g1 gives file:line in reports.
  # No -DNDEBUG: asserts stay on, and tests/main.cpp then enables floating-point traps.
  if ! cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
      -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1" -DMORPHKIT_SANITIZE=address,undefined \
      -DMORPHKIT_BUILD_BENCH=OFF -DMORPHKIT_BUILD_TESTS=ON >"$log" 2>&1; then
    tail -n 40 "$log"
    echo "sanitize: cmake configuration failed (full log: $log)" >&2
    exit 1
  fi
fi
# The glTF validator the CLI tests use is installed by scripts/setup.sh into build/npm.
main_npm="$PWD/${MORPHKIT_BUILD_DIR:-build}/npm"
if [[ -d "$main_npm" && ! -e "$build/npm" ]]; then ln -s "$main_npm" "$build/npm"; fi

echo "sanitize: building in $build/ (log: $log)"
if ! cmake --build "$build" -j"$jobs" >"$log" 2>&1; then
  grep -E -A3 'error|Error' "$log" | head -n 60 || tail -n 40 "$log"
  echo "sanitize: build failed (full log: $log)" >&2
  exit 1
fi
built=$(date +%s)
echo "sanitize: build took $((built - start)) s"

# halt_on_error: the first report ends the process with a non-zero code, failing the test.
export ASAN_OPTIONS="${ASAN_OPTIONS:-halt_on_error=1:detect_leaks=1:abort_on_error=0:strict_string_checks=1:detect_stack_use_after_return=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-halt_on_error=1:print_stacktrace=1}"
set +e
ctest --test-dir "$build" --output-on-failure -j"$jobs" "$@"
rc=$?
set -e
end=$(date +%s)
echo "sanitize: tests took $((end - built)) s, total $((end - start)) s, ctest exit code $rc"
exit "$rc"
