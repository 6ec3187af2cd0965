#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Evaluates ct-triangulate on keyframe sequences (issue 23): one mesh valid in all K shapes.
#   1. COUNT seeded random sequences (scripts/make-sequences.py SEED): 3 to 5 polygons of 8 to 200
#      vertices from different families, identity correspondence.
#   2. Kimia-99 sequences from different classes (when DIR exists): human -> airplane -> fish,
#      human -> airplane -> fish -> hand, and the loop human -> airplane -> hand -> human, for
#      each instance 1..11, resampled to -n vertices.
#   3. arap-interp through the Kimia sequences' meshes (when arap-interp is built), smooth and
#      piecewise: each 3-shape mesh plain and with --loop, each 4-shape mesh plain; -f frames per
#      segment plus the keyframe times +- 1e-4 (scripts/keyframe-smoothness.py measures them);
#      ARAP_OPTIONS (environment) adds options to every arap-interp run.
# Usage: scripts/eval-keyframes.sh [-c COUNT] [-s SEED] [-n VERTICES] [-f FRAMES] [-k] [DIR]
#   -c   random sequences (default 500)    -s  seed (default 1)
#   -n   Kimia boundary vertices (default 64)
#   -f   frames per segment for part 3 (default 20)
#   -k   keep the work folder (printed at the end)
#   DIR  folder with trainimageC_K.png (default ../shared/data/shapes/kimia99 from the repo root)
# Prints the valid count, and Steiner points and smallest angles over all K meshes (median, 90th
# percentile, max); for part 3 per mode the most inverted triangles in a frame, the largest
# keyframe error, the rotation jump ratio (largest per-frame step / median step; the issue's
# target: at most 2) and the velocity change at the keyframes (smooth target: below 10%).
# Exits 1 if any sequence fails (no valid mesh, or an arap-interp run fails).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"

count=500
seed=1
vertices=64
per_segment=20
keep=0
while getopts "c:s:n:f:kh" opt; do
  case "$opt" in
    c) count="$OPTARG" ;;
    s) seed="$OPTARG" ;;
    n) vertices="$OPTARG" ;;
    f) per_segment="$OPTARG" ;;
    k) keep=1 ;;
    *) sed -n '3,23p' "$0" | sed 's/^# \{0,1\}//'; exit 2 ;;
  esac
done
shift $((OPTIND - 1))
dir="${1:-$root/../shared/data/shapes/kimia99}"

source "$root/scripts/lib/eval-common.sh"
tool="$bin/ct-triangulate"
eval_require eval-keyframes "$tool"
eval_work eval-keyframes "$keep"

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

# Part 3: one row per morph: name, mode, loop, exit code, the measures -> morphs.tsv.
: >"$work/morphs.tsv"
interp="$bin/arap-interp"
smooth="$root/scripts/keyframe-smoothness.py"
eps=1e-4
if [[ -x "$interp" && -d "$dir" ]]; then
  while IFS=$'\t' read -r set name shapes rc; do
    [[ "$set" == kimia && "$rc" == 0 ]] || continue
    loops=(0)
    ((shapes == 3)) && loops=(0 1)
    for loop in "${loops[@]}"; do
      segments=$((shapes - 1 + loop))
      times="$(python3 "$smooth" times "$segments" "$per_segment" "$eps")"
      loop_option=()
      ((loop)) && loop_option=(--loop)
      for mode in smooth piecewise; do
        out="$work/$name-$mode-$loop.frames.json"
        set +e
        # shellcheck disable=SC2086
        "$interp" "$work/$name.json" "${loop_option[@]}" --interpolation "$mode" --times "$times" \
          ${ARAP_OPTIONS:-} -o "$out" 2>"$out.err"
        irc=$?
        set -e
        measures="-"
        if ((irc == 0)); then
          measures="$(python3 "$smooth" measure "$work/$name.json" "$out" "$segments" \
            "$per_segment" "$eps" "$loop")"
        fi
        printf '%s\t%s\t%d\t%d\t%s\n' "$name" "$mode" "$loop" "$irc" "$measures" >>"$work/morphs.tsv"
        rm -f "$out"
      done
    done
  done <"$work/results.tsv"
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
morphs = [line.rstrip("\n").split("\t") for line in open(os.path.join(work, "morphs.tsv"))]
for mode in ("smooth", "piecewise"):
    group = [m for m in morphs if m[1] == mode]
    if not group:
        continue
    done = [dict(kv.split("=") for kv in m[4].split()) for m in group if m[3] == "0"]
    bad += len(group) - len(done)
    for m in group:
        if m[3] != "0":
            print(f"  FAILED arap-interp {m[0]} {mode} loop={m[2]} (exit {m[3]})")
    if not done:
        continue
    inv = [int(d["inverted"]) for d in done]
    key = [float(d["keyframe_error"]) for d in done]
    jump = [float(d["jump_ratio"]) for d in done]
    vel = [float(d["velocity_change"]) for d in done]
    print(f"arap-interp --interpolation {mode}: {len(done)} morphs "
          f"({sum(m[2] == '1' for m in group)} looped)")
    print(f"  inverted triangles in a frame: max {max(inv)}; morphs with any: "
          f"{sum(i > 0 for i in inv)}")
    print(f"  keyframe error: max {max(key):.3g}")
    print(f"  rotation jump ratio (largest step / median step): median {q(jump, .5):.3g}, "
          f"max {max(jump):.3g}; morphs at most 2: {sum(j <= 2 for j in jump)} of {len(jump)}")
    print(f"  velocity change at the keyframes: median {100 * q(vel, .5):.3g}%, "
          f"p90 {100 * q(vel, .9):.3g}%, max {100 * max(vel):.3g}%; "
          f"morphs below 10%: {sum(v < 0.1 for v in vel)} of {len(vel)}")
sys.exit(1 if bad else 0)
PY
if ((keep)); then echo "eval-keyframes: kept $work"; fi
exit $status
