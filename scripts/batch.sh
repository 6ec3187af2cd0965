#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Batch run of the tools over a folder of silhouettes with Snakemake on every core of this machine
# (docs/batch.md): triangulate, refine, evaluate, interpolate and render every pair, then one
# summary table in OUT (default out/batch).
#   scripts/batch.sh DIR [SNAKEMAKE ARGS...]
#   scripts/batch.sh ../shared/data/shapes/kimia99 --config pairing=across \
#       'classes=["trainimage4","trainimage5"]'
# Interrupted runs resume where they stopped; a failing pair is reported in the summary.
# In a source checkout it builds the tools first (scripts/setup.sh) and writes below the checkout;
# installed (P/share/morphkit/scripts/batch.sh) it runs the tools of P/bin in the current folder.
# MORPHKIT_BIN=DIR runs the tools in DIR instead.
set -euo pipefail
if (($# < 1)) || [[ $1 == -h || $1 == --help ]]; then
  sed -n '3,12p' "$0" | sed 's/^# \{0,1\}//'
  exit 2
fi
dir=$(cd "$1" && pwd) || { echo "batch: $1: not a folder" >&2; exit 3; }
shift
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
bin=${MORPHKIT_BIN:-}
if [[ -x $root/scripts/setup.sh && -f $root/CMakeLists.txt ]]; then  # a source checkout
  cd "$root"
  scripts/setup.sh
  build="${MORPHKIT_BUILD_DIR:-build}"
  [[ -n $bin ]] || bin="$PWD/$build/bin"
fi
# The folder and the tools go in through a config file, so that the caller's own --config
# (pairing, classes, out, ...) still applies on top. An empty bin lets the Snakefile find the
# tools (the installed prefix's bin, then PATH).
settings=$(mktemp --suffix=.yaml)
trap 'rm -f "$settings"' EXIT
printf 'silhouettes: "%s"\nbin: "%s"\n' "$dir" "$bin" >"$settings"
snakemake -s "$root/workflow/Snakefile" --configfile "$root/workflow/config.yaml" "$settings" \
  --cores all --keep-going --rerun-incomplete "$@"
