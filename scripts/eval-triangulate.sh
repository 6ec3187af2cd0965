#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Evaluates ct-triangulate on the Kimia-99 silhouette pairs of the thesis:
#   human -> airplane (4_x x 5_y), human -> human (4_x x 4_y, x < y), fish -> ray (1_x x 8_y),
#   quadruped -> quadruped (3_x x 3_y, x < y).
# Usage: scripts/eval-triangulate.sh [-n VERTICES] [-k] [DIR]
#   DIR  folder with trainimageC_K.png (default ../shared/data/shapes/kimia99 from the repo root)
#   -n   both silhouettes are resampled to this many boundary vertices (default 64)
#   -k   keep the per-pair reports and meshes (printed at the end) instead of deleting them
# Prints one row per pair and the totals; exits 1 if any pair fails (no valid mesh).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"

vertices=64
keep=0
while getopts "n:kh" opt; do
  case "$opt" in
    n) vertices="$OPTARG" ;;
    k) keep=1 ;;
    *) sed -n '3,10p' "$0" | sed 's/^# \{0,1\}//'; exit 2 ;;
  esac
done
shift $((OPTIND - 1))
dir="${1:-$root/../shared/data/shapes/kimia99}"

if [[ ! -d "$dir" ]]; then
  echo "eval-triangulate: $dir not found; nothing to evaluate (the Kimia-99 data is not shipped)"
  exit 0
fi
"$root/scripts/setup.sh"
source "$root/scripts/lib/eval-common.sh"
tool="$bin/ct-triangulate"
eval_require eval-triangulate "$tool"
eval_work eval-triangulate "$keep"

# Class pairs of the thesis; "<" keeps only x < y within one class.
pairs=()
for group in "4 5 all" "4 4 <" "1 8 all" "3 3 <"; do
  read -r c d rule <<<"$group"
  for x in $(seq 1 11); do
    for y in $(seq 1 11); do
      if [[ "$rule" == "all" ]] || ((x < y)); then pairs+=("${c}_$x ${d}_$y"); fi
    done
  done
done

: >"$work/results.tsv"
for pair in "${pairs[@]}"; do
  read -r a b <<<"$pair"
  src="$dir/trainimage$a.png"
  tgt="$dir/trainimage$b.png"
  name="${a}-${b}"
  [[ -f "$src" && -f "$tgt" ]] || continue
  set +e
  "$tool" "$src" "$tgt" --vertices "$vertices" --check -o "$work/$name.json" \
    --report "$work/$name.report.json" 2>"$work/$name.err"
  rc=$?
  set -e
  printf '%s\t%s\t%s\n' "$name" "$rc" "$work/$name.report.json" >>"$work/results.tsv"
done

status=0
python3 - "$work/results.tsv" "$vertices" <<'PY' || status=$?
import json, sys

rows, failures = [], []
for line in open(sys.argv[1]):
    name, rc, report = line.rstrip("\n").split("\t")
    if rc == "0":
        r = json.load(open(report))
        rows.append((name, True, r))
    else:
        err = open(report[: -len(".report.json")] + ".err").read().strip().splitlines()
        failures.append((name, rc, err[-1] if err else "no message"))
        rows.append((name, False, None))

print(f"ct-triangulate on Kimia-99 pairs, --vertices {sys.argv[2]}")
def class_pair(name):  # "4_2-5_10" -> "4-5"
    a, b = name.split("-")
    return a.split("_")[0] + "-" + b.split("_")[0]


groups = {"4-5": "human-airplane", "4-4": "human-human", "1-8": "fish-ray", "3-3": "quadrupeds"}
print("(min src/tgt: smallest triangle angle of the source/target mesh, degrees)")
print(f"{'pair':<10} {'valid':<5} {'vertices':>8} {'steiner':>7} {'min src':>8} {'min tgt':>8} "
      f"{'seconds':>8}")
for name, ok, r in rows:
    if ok:
        print(f"{name:<10} {'yes':<5} {r['vertices']:>8} {r['steiner_points']:>7} "
              f"{r['source']['min_angle']:>8.3f} {r['target']['min_angle']:>8.3f} "
              f"{r['seconds']:>8.3f}")
    else:
        print(f"{name:<10} {'NO':<5} {'-':>8} {'-':>7} {'-':>8} {'-':>8} {'-':>8}")

done = [r for _, ok, r in rows if ok]
mins = [m for r in done for m in (r["source"]["min_angle"], r["target"]["min_angle"])]
print()
for key, label in groups.items():
    group = [(ok, r) for name, ok, r in rows if class_pair(name) == key]
    if group:
        valid = [r for ok, r in group if ok]
        steiner = sum(r["steiner_points"] for r in valid)
        print(f"{label:<15} pairs {len(group):>4}  valid {len(valid):>4}  Steiner points {steiner:>6}")
print(f"pairs: {len(rows)}  valid: {len(done)}  failed: {len(failures)}")
if done:
    print(f"total Steiner points: {sum(r['steiner_points'] for r in done)}  "
          f"mean Steiner points per pair: {sum(r['steiner_points'] for r in done) / len(done):.1f}")
    print(f"min angle (degrees, both meshes): mean {sum(mins) / len(mins):.3f}  min {min(mins):.3g}")
    print(f"total seconds (triangulation only): {sum(r['seconds'] for r in done):.3f}")
for name, rc, message in failures:
    print(f"FAILED {name} (exit {rc}): {message}")
sys.exit(1 if failures or not rows else 0)
PY
if ((keep == 1)); then echo "eval-triangulate: reports and meshes kept in $work"; fi
exit "$status"
