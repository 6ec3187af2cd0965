#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# The refinement protocol of ct-refine(1) (EVALUATION): scripts/eval-refine.sh on one half of the pairs
# (tune: Kimia-99 classes 1-4; report: classes 5-9 and generated shapes) at every resolution
# (ct-triangulate's native contour, 32, 64 and 128 vertices), then one summary table: per
# resolution the pairs that reach min(20, corner limit, compatible corner limit) in both meshes,
# those below the floor min(10, corner limit, compatible corner limit, modulus bound), the
# median and mean Steiner count against the median input vertex count, and the median and
# largest refinement time; then the reach per group.
# Usage: scripts/eval-refine-generalise.sh tune|report [-r "RESOLUTIONS"] [-x "ARGS"] [-e EVERY]
#   -r  resolutions (default "native 32 64 128"); -x more ct-refine options; -e every EVERY-th pair
# Uses the tools of $MORPHKIT_BUILD_DIR (default build/) as they are (no setup); the per-run
# tables go to OUT/eval-refine-SET-RES.txt with OUT=${EVAL_OUT:-out/eval-refine}.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
set_name="${1:-}"
[[ $set_name == tune || $set_name == report ]] || { sed -n '3,14p' "$0" | sed 's/^# \{0,1\}//'; exit 2; }
shift
resolutions="native 32 64 128" extra="" every=1
while getopts "r:x:e:" opt; do
  case "$opt" in
    r) resolutions="$OPTARG" ;;
    x) extra="$OPTARG" ;;
    e) every="$OPTARG" ;;
    *) exit 2 ;;
  esac
done
out="${EVAL_OUT:-$root/out/eval-refine}"
mkdir -p "$out"
status=0
for r in $resolutions; do
  echo "eval-refine-generalise: $set_name at $r vertices" >&2
  "$root/scripts/eval-refine.sh" -S -s "$set_name" -n "$r" -e "$every" ${extra:+-x "$extra"} \
    -j "$out/eval-refine-$set_name-$r.json" >"$out/eval-refine-$set_name-$r.txt" 2>&1 || status=1
done
python3 - "$out" "$set_name" $resolutions <<'PY'
import json, os, sys
out, set_name, resolutions = sys.argv[1], sys.argv[2], sys.argv[3:]
print(f"ct-refine protocol, {set_name} pairs (ct-refine(1), EVALUATION); reached: both meshes at "
      "min(20, corner limit, compatible corner limit)")
print(f"{'vertices':<9} {'pairs':>5} {'reached':>12} {'below floor':>11} {'Steiner med':>11} "
      f"{'mean':>7} {'input med':>9} {'s median':>8} {'s max':>7} {'> 10 s':>6}")
groups = {}
for r in resolutions:
    path = f"{out}/eval-refine-{set_name}-{r}.json"
    if not os.path.exists(path):
        print(f"{r:<9} (no result: see {out}/eval-refine-{set_name}-{r}.txt)")
        continue
    s = json.load(open(path))
    pct = 100.0 * s["reached"] / max(s["pairs"], 1)
    print(f"{r:<9} {s['pairs']:>5} {s['reached']:>4} ({pct:5.1f}%) {s['below_floor']:>11} "
          f"{s.get('steiner_median', 0):>11g} {s.get('steiner_mean', 0):>7.1f} "
          f"{s.get('input_vertices_median', 0):>9g} {s.get('seconds_median', 0):>8.2f} "
          f"{s.get('seconds_max', 0):>7.1f} {s.get('over_10_s', 0):>6}")
    for g, c in s["groups"].items():
        groups.setdefault(g, {})[r] = c
print()
print("reached per group (pairs reached / pairs, below floor):")
for g, per in groups.items():
    print(f"  {g:<28} " + "  ".join(f"{r}: {c['reached']}/{c['pairs']} ({c['below_floor']})"
                                    for r, c in per.items()))
PY
exit "$status"
