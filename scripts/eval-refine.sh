#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Evaluates ct-refine: triangulates (ct-triangulate) and refines (ct-refine) polygon pairs.
# Usage: scripts/eval-refine.sh [-s SET] [-n VERTICES] [-a DEG] [-e EVERY] [-x "ARGS"] [-t "ARGS"]
#                               [-j FILE] [-k] [-S] [DIR]
#   DIR  folder with trainimageC_K.png (default ../shared/data/shapes/kimia99 from the repo root);
#        when it is absent only the project's own pairs are evaluated
#   -s   the pairs (ct-refine(1), "EVALUATION"):
#        current (default): the polygon pairs of testdata/polygons/corpus.txt and the 352 Kimia-99
#          pairs of scripts/eval-triangulate.sh (human-airplane, human-human, fish-ray, quadrupeds);
#        tune: Kimia-99 classes 1-4 only (fish, rabbits, quadrupeds, humans): each instance
#          against the next in its class, and rabbit x against quadruped x (51 pairs);
#        report: Kimia-99 classes 5-9 only (airplanes, heads, hands, rays, tools): each instance
#          against the next in its class, and airplane x against ray x (61 pairs), and 24 pairs
#          of generated shapes (scripts/make-shapes.py, seed 1: blobs, stars, combs, spirals,
#          bent strips). Nothing is tuned on the report set.
#   -n   silhouettes and generated shapes are resampled to this many boundary vertices (default
#        64); "native" keeps ct-triangulate's own contour (no --vertices); the corpus pairs are
#        never resampled
#   -a   ct-refine --min-angle (default 20)
#   -e   evaluate only every EVERY-th pair (default 1: all)
#   -x   more ct-refine options, e.g. -x --no-remesh
#   -t   more ct-triangulate options, e.g. -t "--match arclength"
#   -j   also write the totals as JSON to FILE (scripts/eval-refine-generalise.sh reads it)
#   -k   keep the meshes and reports (printed at the end) instead of deleting them
#   -S   skip scripts/setup.sh and use the tools already built
# The targets are min(-a, corner limit of the mesh, compatible corner limit of the pair), as in
# ct-refine(1); the totals also count them with the per-mesh corner limits alone.
# Prints one row per pair and the totals, then for pairs of at most 32 input vertices the modulus
# bound of ct-eval(1) (what no compatible mesh reaches); exits 1 if any pair fails or a refined
# mesh is invalid.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"

vertices=64
angle=20
every=1
keep=0
setup=1
extra=()
tri_extra=()
set_name=current
json_out=""
while getopts "s:n:a:e:x:t:j:kSh" opt; do
  case "$opt" in
    s) set_name="$OPTARG" ;;
    j) json_out="$OPTARG" ;;
    n) vertices="$OPTARG" ;;
    a) angle="$OPTARG" ;;
    e) every="$OPTARG" ;;
    x) read -r -a extra <<<"$OPTARG" ;;
    t) read -r -a tri_extra <<<"$OPTARG" ;;
    k) keep=1 ;;
    S) setup=0 ;;
    *) sed -n '3,34p' "$0" | sed 's/^# \{0,1\}//'; exit 2 ;;
  esac
done
shift $((OPTIND - 1))
dir="${1:-$root/../shared/data/shapes/kimia99}"

if ((setup == 1)); then "$root/scripts/setup.sh"; fi
build="${MORPHKIT_BUILD_DIR:-build}"
[[ "$build" = /* ]] || build="$root/$build"
triangulate="$build/bin/ct-triangulate"
refine="$build/bin/ct-refine"
check="$build/tests/cli/cli-check"
evaluate="$build/bin/ct-eval"

work="$(mktemp -d "${TMPDIR:-/tmp}/eval-refine.XXXXXX")"
if ((keep == 0)); then trap 'rm -rf "$work"' EXIT; fi

inputs=()
kimia() {  # kimia C X D Y: the pair trainimageC_X -> trainimageD_Y, when both files are there
  if [[ -f "$dir/trainimage$1_$2.png" && -f "$dir/trainimage$3_$4.png" ]]; then
    inputs+=("$1_$2-$3_$4 $dir/trainimage$1_$2.png $dir/trainimage$3_$4.png")
  fi
}
polygons() {  # polygons DIR: every DIR/NAME.source.json with its NAME.target.json
  for src in "$1"/*.source.json; do
    inputs+=("$(basename "$src" .source.json) $src ${src%.source.json}.target.json")
  done
}
[[ -d "$dir" ]] || echo "eval-refine: $dir not found; only the project's own pairs are evaluated (the Kimia-99 data is not shipped)"
case "$set_name" in
  current)
    # Corpus pairs become polygon JSON files (identity correspondence, as in the corpus tests).
    python3 "$root/scripts/corpus.py" "$root/testdata/polygons/corpus.txt" "$work"
    polygons "$work"
    for group in "4 5 all" "4 4 <" "1 8 all" "3 3 <"; do
      read -r c d rule <<<"$group"
      for x in $(seq 1 11); do
        for y in $(seq 1 11); do
          if [[ "$rule" == "all" ]] || ((x < y)); then kimia "$c" "$x" "$d" "$y"; fi
        done
      done
    done
    ;;
  tune|report)
    if [[ $set_name == tune ]]; then classes="1 2 3 4" cross="2 3"; else classes="5 6 7 8 9" cross="5 8"; fi
    for c in $classes; do
      for x in $(seq 1 10); do kimia "$c" "$x" "$c" $((x + 1)); done
    done
    read -r c d <<<"$cross"
    for x in $(seq 1 11); do kimia "$c" "$x" "$d" "$x"; done
    if [[ $set_name == report ]]; then
      mkdir -p "$work/generated"
      python3 "$root/scripts/make-shapes.py" 1 24 "$work/generated"
      polygons "$work/generated"
    fi
    ;;
  *) echo "eval-refine: unknown set $set_name (current, tune or report)" >&2; exit 2 ;;
esac
if ((every > 1)); then
  picked=()
  for i in "${!inputs[@]}"; do ((i % every == 0)) && picked+=("${inputs[$i]}"); done
  inputs=("${picked[@]}")
fi

: >"$work/results.tsv"
for entry in "${inputs[@]}"; do
  read -r name src tgt <<<"$entry"
  resample=()
  [[ "$name" == corpus-* || "$vertices" == native ]] || resample=(--vertices "$vertices")
  set +e
  "$triangulate" "$src" "$tgt" "${resample[@]}" "${tri_extra[@]}" -o "$work/$name.mesh.json" \
    --report "$work/$name.tri.json" 2>"$work/$name.err"
  rc=$?
  if ((rc == 0)); then
    "$refine" "$work/$name.mesh.json" --min-angle "$angle" "${extra[@]}" -o "$work/$name.refined.json" \
      --report "$work/$name.ref.json" 2>"$work/$name.err"
    rc=$?
  fi
  valid=no
  if ((rc == 0)) && "$check" mesh "$work/$name.refined.json" >>"$work/$name.err" 2>&1; then valid=yes; fi
  # Pairs of at most 32 input vertices are small enough for the modulus bound (ct-eval(1)).
  if [[ $valid == yes ]] && python3 -c "import json,sys; r=json.load(open(sys.argv[1])); sys.exit(r['vertices'] - r['steiner_points'] > 32)" "$work/$name.tri.json" 2>/dev/null; then
    "$evaluate" "$work/$name.refined.json" --modulus-bound -o "$work/$name.bound.json" \
      2>>"$work/$name.err" || rm -f "$work/$name.bound.json"
  fi
  set -e
  printf '%s\t%s\t%s\t%s\n' "$name" "$rc" "$valid" "$work/$name" >>"$work/results.tsv"
done

status=0
python3 - "$work/results.tsv" "$angle" "$vertices" "$set_name" "$json_out" <<'PY' || status=$?
import json, os, sys

target = float(sys.argv[2])
set_name, json_out = sys.argv[4], sys.argv[5]
rows, failures, base_of = [], [], {}
for line in open(sys.argv[1]):
    name, rc, valid, base = line.rstrip("\n").split("\t")
    base_of[name] = base
    if rc == "0" and valid == "yes":
        rows.append((name, json.load(open(base + ".tri.json")), json.load(open(base + ".ref.json"))))
    else:
        err = open(base + ".err").read().strip().splitlines()
        failures.append((name, rc, err[-1] if err else "invalid refined mesh"))

print(f"ct-triangulate | ct-refine --min-angle {target:g}: the {set_name} pairs "
      f"(resampled to {sys.argv[3]} vertices)")
print("(min before/after: smallest angle of the source/target mesh in degrees; limit: corner limit "
      "of each mesh; reached: both meshes at min(target, corner limit, compat))")
print("(compat: the pair's compatible corner limit, which caps both targets; see ct-refine(1))")
print(f"{'pair':<26} {'valid':<5} {'steiner':>11} {'min src':>13} {'min tgt':>13} "
      f"{'limit src/tgt':>13} {'compat':>6} {'reached':<7} {'seconds':>7}")
reached = below10 = reached_mesh = below10_mesh = 0
groups = {}  # group -> [pairs, reached, below 10]
labels = {"4-5": "human-airplane", "4-4": "human-human", "1-8": "fish-ray", "3-3": "quadrupeds",
          "1-1": "fish", "2-2": "rabbits", "2-3": "rabbit-quadruped", "5-5": "airplanes",
          "6-6": "heads", "7-7": "hands", "8-8": "rays", "9-9": "tools", "5-8": "airplane-ray"}


def group_of(name):
    if name.startswith("corpus-"):
        return "corpus"
    if name.startswith("gen-"):
        return "generated " + "-".join(name.split("-")[2:])
    return labels.get("-".join(part.split("_")[0] for part in name.split("-")), "other")


for name, tri, ref in rows:
    lim = (ref["source"]["corner_limit"], ref["target"]["corner_limit"])
    compat = ref["compatible_corner_limit"]
    got = (ref["source"]["min_angle"], ref["target"]["min_angle"])
    ok = ref["target_met"]
    # The limits: each mesh's own corner limit, capped by the pair's compatible corner limit.
    # Reached within 0.001 degrees, as ct-refine's target_met (ct-refine(1)).
    low = any(g < min(10.0, l, compat) - 1e-3 for g, l in zip(got, lim))
    # Where the modulus bound applies (ct-eval --modulus-bound, at most 32 input vertices), no
    # compatible mesh reaches it: the floor is that bound when it is lower.
    bound_path = base_of[name] + ".bound.json"
    if low and os.path.exists(bound_path):
        bound = json.load(open(bound_path))["modulus_bound"]["angle"]
        low = any(g < min(10.0, l, compat, bound) - 1e-3 for g, l in zip(got, lim))
    reached += ok
    below10 += low
    group = group_of(name)
    counts = groups.setdefault(group, [0, 0, 0])
    counts[0] += 1
    counts[1] += ok
    counts[2] += low
    # The same with the per-mesh corner limits alone (the compatible limit ignored).
    reached_mesh += all(g >= min(target, l) - 1e-3 for g, l in zip(got, lim))
    below10_mesh += any(g < min(10.0, l) - 1e-3 for g, l in zip(got, lim))
    print(f"{name:<26} {'yes':<5} {tri['steiner_points']:>4} -> {ref['steiner_points']:>4} "
          f"{tri['source']['min_angle']:>5.1f} -> {got[0]:>4.1f} {tri['target']['min_angle']:>5.1f} -> "
          f"{got[1]:>4.1f} {lim[0]:>6.1f}/{lim[1]:<6.1f} {compat:>6.1f} {'yes' if ok else 'no':<7} "
          f"{ref['seconds']:>7.3f}")
for name, rc, message in failures:
    print(f"{name:<26} {'NO':<5} (exit {rc}) {message}")

# What no compatible mesh can reach (ct-eval --modulus-bound), next to what the refinement got.
bounds = []
for name, tri, ref in rows:
    path = base_of[name] + ".bound.json"
    if os.path.exists(path):
        b = json.load(open(path))["modulus_bound"]
        bounds.append((name, min(ref["source"]["min_angle"], ref["target"]["min_angle"]), b))
if bounds:
    print()
    print("modulus bound (ct-eval --modulus-bound on the refined mesh; pairs of at most 32 input "
          "vertices): no compatible mesh has all angles >= bound")
    print(f"{'pair':<26} {'min after':>9} {'bound':>6} {'K >=':>8}  vertices")
    for name, got, b in bounds:
        print(f"{name:<26} {got:>9.2f} {b['angle']:>6.1f} {b['distortion']:>8.1f}  "
              + " ".join(str(v) for v in b["vertices"]))
    impossible = [n for n, got, b in bounds if b["angle"] <= 10.0]
    print(f"pairs where no compatible mesh reaches 10 degrees: {len(impossible)}"
          + (f" ({', '.join(impossible)})" if impossible else ""))

n = len(rows) + len(failures)
print()
if rows:
    def mean(xs):
        return sum(xs) / len(xs)
    for label, key in (("before", 1), ("after", 2)):
        mins = [r[key][m]["min_angle"] for r in rows for m in ("source", "target")]
        le20 = [r[key][m]["pct_le_20"] for r in rows for m in ("source", "target")]
        steiner = [r[key]["steiner_points"] for r in rows]
        print(f"{label:<7} min angle mean {mean(mins):6.2f}  lowest {min(mins):6.2f}  "
              f"% angles <= 20: {mean(le20):5.1f}  Steiner points mean {mean(steiner):6.1f}")
print(f"pairs: {n}  valid after refinement: {len(rows)} ({100.0 * len(rows) / max(n, 1):.1f}%)")
print(f"reached min({target:g}, corner limit, compatible corner limit) in both meshes: {reached} "
      f"({100.0 * reached / max(n, 1):.1f}%)")
print(f"below min(10, corner limit, compatible corner limit, modulus bound where computed) in a mesh: {below10}")
print("reached by group: " +
      ", ".join(f"{g} {c[1]}/{c[0]} ({c[2]} below 10)" for g, c in groups.items()))
print(f"with the per-mesh corner limits alone: reached {reached_mesh} "
      f"({100.0 * reached_mesh / max(n, 1):.1f}%), below 10: {below10_mesh}")
def median(xs):
    xs = sorted(xs)
    return 0.5 * (xs[(len(xs) - 1) // 2] + xs[len(xs) // 2]) if xs else 0.0


if rows:
    secs = [r[2]["seconds"] for r in rows]
    steiner = [r[2]["steiner_points"] for r in rows]
    inputs = [r[1]["vertices"] - r[1]["steiner_points"] for r in rows]
    print(f"refinement seconds: total {sum(secs):.2f}  mean per pair {sum(secs) / len(secs):.3f}  "
          f"median {median(secs):.3f}  max {max(secs):.3f}  over 10 s: {sum(x > 10 for x in secs)}")
    print(f"Steiner points after refinement: median {median(steiner):g}  mean "
          f"{sum(steiner) / len(steiner):.1f}  max {max(steiner)}; input vertices median "
          f"{median(inputs):g}")
if json_out:
    summary = {"version": 1, "set": set_name, "vertices": sys.argv[3], "min_angle": target,
               "pairs": n, "valid": len(rows), "reached": reached, "below_floor": below10,
               "groups": {g: {"pairs": c[0], "reached": c[1], "below_floor": c[2]}
                          for g, c in groups.items()}}
    if rows:
        summary.update({
            "steiner_median": median(steiner), "steiner_mean": sum(steiner) / len(steiner),
            "steiner_max": max(steiner), "input_vertices_median": median(inputs),
            "seconds_median": median(secs), "seconds_max": max(secs),
            "over_10_s": sum(x > 10 for x in secs)})
    with open(json_out, "w") as f:
        json.dump(summary, f, indent=1)
sys.exit(1 if failures or n == 0 else 0)
PY
if ((keep == 1)); then echo "eval-refine: meshes and reports kept in $work"; fi
exit "$status"
