#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Evaluates ct-triangulate on keyframe sequences (issue 23): one mesh valid in all K shapes.
#   1. COUNT seeded random sequences (scripts/make-sequences.py SEED): 3 to 5 polygons of 8 to 200
#      vertices from different families, identity correspondence.
#   2. Kimia-99 sequences from different classes (when DIR exists): human -> airplane -> fish,
#      human -> airplane -> fish -> hand, and the loop human -> airplane -> hand -> human, for
#      each instance 1..11, resampled to -n vertices.
# Usage: scripts/eval-keyframes.sh [-c COUNT] [-s SEED] [-n VERTICES] [-k] [DIR]
#   -c   random sequences (default 500)    -s  seed (default 1)
#   -n   Kimia boundary vertices (default 64)
#   -k   keep the work folder (printed at the end)
#   DIR  folder with trainimageC_K.png (default ../shared/data/shapes/kimia99 from the repo root)
# Prints the valid count, and Steiner points and smallest angles over all K meshes (median, 90th
# percentile, max); exits 1 if any sequence fails (no valid mesh).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"

count=500
seed=1
vertices=64
keep=0
while getopts "c:s:n:kh" opt; do
  case "$opt" in
    c) count="$OPTARG" ;;
    s) seed="$OPTARG" ;;
    n) vertices="$OPTARG" ;;
    k) keep=1 ;;
    *) sed -n '3,14p' "$0" | sed 's/^# \{0,1\}//'; exit 2 ;;
  esac
done
shift $((OPTIND - 1))
dir="${1:-$root/../shared/data/shapes/kimia99}"

build="${MORPHKIT_BUILD_DIR:-build}"
[[ "$build" = /* ]] || build="$root/$build"
tool="$build/bin/ct-triangulate"
if [[ ! -x "$tool" ]]; then
  echo "eval-keyframes: $tool not found (build the ct-triangulate target first)" >&2
  exit 2
fi
work="$(mktemp -d "${TMPDIR:-/tmp}/eval-keyframes.XXXXXX")"
if ((keep == 0)); then trap 'rm -rf "$work"' EXIT; fi

# One row per sequence: set, name, shapes, exit code (a report when 0) -> results.tsv.
: >"$work/results.tsv"
run() {  # run SET NAME FILE... [-- OPTIONS...]
  local set="$1" name="$2"
  shift 2
  local files=() options=()
  while (($#)) && [[ "$1" != "--" ]]; do files+=("$1"); shift; done
  (($#)) && shift && options=("$@")
  set +e
  "$tool" "${files[@]}" "${options[@]}" --check -o "$work/$name.json" \
    --report "$work/$name.report.json" 2>"$work/$name.err"
  local rc=$?
  set -e
  printf '%s\t%s\t%d\t%d\n' "$set" "$name" "${#files[@]}" "$rc" >>"$work/results.tsv"
}

mkdir -p "$work/random"
python3 "$root/scripts/make-sequences.py" "$seed" "$count" "$work/random"
while IFS=$'\t' read -r i n families; do
  files=()
  for k in $(seq 0 $((3 + i % 3 - 1))); do files+=("$work/random/seq-$i-$k.json"); done
  run random "random-$i" "${files[@]}"
done <"$work/random/sequences.tsv"

if [[ -d "$dir" ]]; then
  for x in $(seq 1 11); do
    img() { echo "$dir/trainimage$1_$x.png"; }
    run kimia "kimia3-$x" "$(img 4)" "$(img 5)" "$(img 1)" -- --vertices "$vertices"
    run kimia "kimia4-$x" "$(img 4)" "$(img 5)" "$(img 1)" "$(img 7)" -- --vertices "$vertices"
    run kimia "loop-$x" "$(img 4)" "$(img 5)" "$(img 7)" "$(img 4)" -- --vertices "$vertices"
  done
else
  echo "eval-keyframes: $dir not found; Kimia-99 sequences skipped"
fi

status=0
python3 - "$work" <<'PY' || status=$?
import json, os, sys
work = sys.argv[1]
rows = [line.rstrip("\n").split("\t") for line in open(os.path.join(work, "results.tsv"))]

def q(values, p):
    values = sorted(values)
    return values[min(len(values) - 1, int(p * (len(values) - 1) + 0.5))] if values else float("nan")

for name in ("random", "kimia"):
    group = [r for r in rows if r[0] == name]
    if not group:
        continue
    ok = [r for r in group if r[3] == "0"]
    steiner, angle, per_shape, degenerate = [], [], [], 0
    for r in ok:
        rep = json.load(open(os.path.join(work, r[1] + ".report.json")))
        degenerate += any(rep[f"shape_{k}"]["degenerate_triangles"] > 0 for k in range(rep["shapes"]))
        steiner.append(rep["steiner_points"])
        angle.append(rep["min_angle"])
        per_shape.append(rep["steiner_points"] / max(1, rep["correspondence"]["vertices"]))
    print(f"{name}: {len(ok)} of {len(group)} sequences valid in all K meshes")
    if ok:
        print(f"  Steiner points: median {q(steiner, .5)}, p90 {q(steiner, .9)}, max {max(steiner)}; "
              f"per input vertex: median {q(per_shape, .5):.2f}, max {max(per_shape):.2f}")
        print(f"  smallest angle over all K (degrees): median {q(angle, .5):.3g}, "
              f"p10 {q(angle, .1):.3g}, min {min(angle):.3g}")
        print(f"  sequences with a triangle positive only in exact arithmetic in some shape: "
              f"{degenerate} of {len(ok)}")
    for r in group:
        if r[3] != "0":
            err = open(os.path.join(work, r[1] + ".err")).read().strip().splitlines()
            print(f"  FAILED {r[1]} ({r[2]} shapes, exit {r[3]}): {err[-1] if err else ''}")
bad = sum(r[3] != "0" for r in rows)
sys.exit(1 if bad else 0)
PY
if ((keep)); then echo "eval-keyframes: kept $work"; fi
exit $status
