#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Wall time of scripts/batch.sh on 40 Kimia-99 human-airplane pairs (issue 27, docs/batch.md):
# humans trainimage4_1..4 to airplanes trainimage5_1..10, read from DIR (default
# ../shared/data/shapes/kimia99, never copied), 64 vertices, contact sheets rendered. Every run
# starts from an empty OUT (default out/batch40) so nothing is reused; prints the wall time, the
# load average at the start and the summary's totals. BIN=FOLDER runs other tools (for example
# those of an older commit) through the same workflow.
#   bench/batch40.sh [DIR] [OUT]
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
dir="${1:-../shared/data/shapes/kimia99}"
out="${2:-out/batch40}"
[[ -d "$dir" ]] || { echo "batch40: $dir: not a folder (needs ../shared/data)" >&2; exit 3; }
scripts/setup.sh
pairs=""
for h in 1 2 3 4; do
  for a in 1 2 3 4 5 6 7 8 9 10; do pairs+="[\"trainimage4_$h\",\"trainimage5_$a\"],"; done
done
extra=()
if [[ -n "${BIN:-}" ]]; then extra=("bin=$(cd "$BIN" && pwd)"); fi
rm -rf "$out"
mkdir -p "$(dirname "$out")"
load=$(cut -d' ' -f1 /proc/loadavg)
start=$(date +%s.%N)
scripts/batch.sh "$dir" --config pairing=list "pairs=[${pairs%,}]" "out=$out" "${extra[@]}" \
  >"$out.log" 2>&1 ||
  { tail -n 20 "$out.log"; echo "batch40: batch failed (log: $out.log)" >&2; exit 1; }
end=$(date +%s.%N)
awk -v s="$start" -v e="$end" -v l="$load" -v c="$(nproc)" 'BEGIN {
  printf "batch40: 40 pairs, wall time %.1f s (load average %s at the start, %d cores)\n", e - s, l, c }'
grep -E '^\| (pairs ok|seconds)' "$out/summary.md" || true
