#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Installs the Debian packages morphkit needs (only the missing ones), configures build/ once and
# builds everything. Idempotent: with everything in place it takes seconds. Works from any folder.
# MORPHKIT_BUILD_DIR (default build) names the build folder for this and the other scripts.
# MORPHKIT_WERROR=ON (.ci/run sets it) makes compiler warnings errors in a newly configured build.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
build="${MORPHKIT_BUILD_DIR:-build}"

packages=(cmake g++ make libcgal-dev libgmp-dev libmpfr-dev libeigen3-dev nlohmann-json3-dev
  libcli11-dev libtinygltf-dev catch2 libopencv-core-dev libopencv-imgproc-dev libpng-dev
  libjpeg62-turbo-dev libbenchmark-dev liblbfgspp-dev python3)
# The manual pages (pandoc turns docs/man/*.md into roff; man-db and groff-base render them in
# the install test) and the Debian package (dpkg-dev: dpkg-shlibdeps, dpkg-deb).
packages+=(pandoc man-db groff-base dpkg-dev)

source scripts/apt-packages.sh
install_missing "build and test dependencies" "${packages[@]}"
# Snakemake drives the batch workflow (workflow/Snakefile, scripts/batch.sh) and its CI test.
if ! command -v snakemake >/dev/null 2>&1; then apt_install "for the batch workflow" snakemake; fi
# The Khronos glTF-Validator (npm) checks arap-interp's glTF output in the CLI tests.
if ! command -v npm >/dev/null 2>&1; then apt_install "for the glTF validator" nodejs npm; fi
if [[ ! -d "$build/npm/node_modules/gltf-validator" ]]; then
  echo "setup: installing gltf-validator into $build/npm/"
  mkdir -p "$build/npm"
  npm install --prefix "$build/npm" --no-audit --no-fund --loglevel=error \
    gltf-validator@2.0.0-dev.3.10 >/dev/null
fi

log="$build/setup.log"
if [[ ! -f "$build/CMakeCache.txt" ]]; then
  echo "setup: configuring $build/"
  mkdir -p "$build"
  if ! cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release \
      -DMORPHKIT_WERROR="${MORPHKIT_WERROR:-OFF}" >"$log" 2>&1; then
    tail -n 40 "$log"
    echo "setup: cmake configuration failed (full log: $log)" >&2
    exit 1
  fi
fi

echo "setup: building in $build/ (log: $log)"
if ! cmake --build "$build" -j"$(nproc)" >"$log" 2>&1; then
  grep -E -A3 'error|Error' "$log" | head -n 60 || tail -n 40 "$log"
  echo "setup: build failed (full log: $log)" >&2
  exit 1
fi
