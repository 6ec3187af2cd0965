#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Batch run of the tools over a folder of silhouettes with Snakemake on every core of this machine
# (docs/batch.md): triangulate, refine, evaluate, interpolate and render every pair, then one
# summary table in OUT (default out/batch).
#   scripts/batch.sh DIR [SNAKEMAKE ARGS...]
#   scripts/batch.sh ../shared/data/shapes/kimia99 --config pairing=across \
#       'classes=["trainimage4","trainimage5"]'
# Interrupted runs resume where they stopped; a failing pair is reported in the summary.
set -euo pipefail
if (($# < 1)) || [[ $1 == -h || $1 == --help ]]; then
  sed -n '3,9p' "$0" | sed 's/^# \{0,1\}//'
  exit 2
fi
dir=$(cd "$1" && pwd) || { echo "batch: $1: not a folder" >&2; exit 3; }
shift
cd "$(dirname "${BASH_SOURCE[0]}")/.."
scripts/setup.sh
build="${MORPHKIT_BUILD_DIR:-build}"
# The folder and the tools go in through a config file, so that the caller's own --config
# (pairing, classes, out, ...) still applies on top.
settings=$(mktemp --suffix=.yaml)
trap 'rm -f "$settings"' EXIT
printf 'silhouettes: "%s"\nbin: "%s"\n' "$dir" "$PWD/$build/bin" >"$settings"
snakemake -s workflow/Snakefile --configfile workflow/config.yaml "$settings" --cores all \
  --keep-going --rerun-incomplete "$@"
