#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Evaluates ct-triangulate on shapes with holes (issue 22): seeded random pairs of polygons with
# 1 to 3 holes (holes near each other and near the outer loop, so that straight cuts collide,
# drawn independently in source and target), plus the project's own pairs with holes
# (testdata/polygons/*_hole*.json, testdata/silhouettes/ring.png and frame.png) and one large
# pair (two holes, 200 vertices on every loop: the holes side by side against one above the other);
# then seeded random pairs of shapes of 2 and 3 parts (part j of pair i with (i + j) % 3 holes,
# the parts side by side about 0.6 apart) and the project's pairs of several parts
# (testdata/polygons/frame_and_square.json and disc_and_ring.json, testdata/silhouettes/discs.png
# and blocks.png).
# The fixed pairs and the first -r random pairs then go through ct-refine (defaults: --min-angle
# 20) and ct-eval; the fixed pairs also through arap-interp (101 frames, smoothstep), counting
# inverted triangles (refining a random pair takes up to minutes: independently drawn holes make
# a pair far from similar).
# Usage: scripts/eval-holes.sh [-n PAIRS] [-m PART_PAIRS] [-r REFINED] [-s FIRST_SEED] [-k]
#   -n  random pairs (default 100)   -m  random pairs of several parts (default 100)
#   -r  of each which refined (default 10)   -s  first seed (default 10000)   -k  keep the work
#   folder
# A candidate shape the tool refuses as invalid (exit 3: the generator drew a hole touching
# another loop) is redrawn with the next seed and counted as a redraw, not as a failure.
# Prints one row per fixed pair (seconds: triangulation and refinement wall time, from the
# reports; reached: both refined meshes at min(20 degrees, their corner limit), from ct-eval),
# then totals over the random pairs; exits 1 if any pair that the tool accepted fails (exit other
# than 0 and 3, or a mesh that cli-check refuses, after ct-triangulate or after ct-refine).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
pairs=100
part_pairs=100
refined=10
seed=10000
keep=0
while getopts "n:m:r:s:kh" opt; do
  case "$opt" in
    n) pairs="$OPTARG" ;;
    m) part_pairs="$OPTARG" ;;
    r) refined="$OPTARG" ;;
    s) seed="$OPTARG" ;;
    k) keep=1 ;;
    *) sed -n '3,25p' "$0" | sed 's/^# \{0,1\}//'; exit 2 ;;
  esac
done
source "$root/scripts/lib/eval-common.sh"
tool="$bin/ct-triangulate"
check="$build/tests/cli/cli-check"
eval_require eval-holes "$tool" "$bin/ct-refine" "$bin/ct-eval" "$bin/arap-interp" "$check"
eval_work eval-holes "$keep"

# shapes FIRST_SEED PAIRS DIR: for each pair i, candidates DIR/i_k_{p,q}.json (k = 0..19), random
# polygons with holes as polygon JSON version 2: 1 + i % 3 holes of 3 + (i / 3 + k) % 4 vertices,
# an outer loop of 6 + i % 7 vertices; source and target drawn independently.
shapes() {
  python3 - "$@" <<'PY'
import json, math, os, random, sys
first, pairs, out = int(sys.argv[1]), int(sys.argv[2]), sys.argv[3]
part_pairs = int(sys.argv[4])
def blob(rng, n, cx, cy, r, lo, cw):
    phase = rng.uniform(0, 2 * math.pi)
    pts = []
    for k in range(n):
        t = phase + 2 * math.pi * (k + rng.uniform(0.1, 0.9)) / n
        rho = r * rng.uniform(lo, 1.0)
        pts.append((round(cx + rho * math.cos(t), 6), round(cy + rho * math.sin(t), 6)))
    return pts[::-1] if cw else pts
def loop(pts):
    return "[" + ", ".join("[%r, %r]" % p for p in pts) + "]"
def shape(seed, outer, sizes):
    rng = random.Random(seed)
    holes = []
    for n in sizes:
        rho, t = 0.7 * math.sqrt(rng.random()), rng.uniform(0, 2 * math.pi)
        holes.append(blob(rng, n, rho * math.cos(t), rho * math.sin(t), rng.uniform(0.05, 0.2), 0.6, True))
    return ('{"version": 2, "polygon": %s, "holes": [%s]}\n' %
            (loop(blob(rng, outer, 0, 0, 1, 0.7, False)), ", ".join(loop(h) for h in holes)))
def wavy(cx, cy, rx, ry, n, seed, cw):
    rng = random.Random(seed)
    pts = []
    for k in range(n):
        t = 2 * math.pi * k / n
        f = 1 + 0.05 * math.sin(5 * t) + 0.01 * rng.uniform(-1, 1)
        pts.append((round(cx + rx * f * math.cos(t), 6), round(cy + ry * f * math.sin(t), 6)))
    return pts[::-1] if cw else pts
for name, loops in [("big_p", [(0, 0, 1.0, 1.0), (-0.45, 0, 0.25, 0.25), (0.45, 0, 0.25, 0.25)]),
                    ("big_q", [(0, 0, 1.3, 0.8), (0, 0.35, 0.3, 0.2), (0, -0.35, 0.3, 0.2)])]:
    L = [wavy(*c, 200, first + k, k > 0) for k, c in enumerate(loops)]
    with open(os.path.join(out, name + ".json"), "w") as f:
        f.write('{"version": 2, "polygon": %s, "holes": [%s]}\n' %
                (loop(L[0]), ", ".join(loop(h) for h in L[1:])))
seed = first
for i in range(pairs):
    sizes = [3 + (i // 3 + k) % 4 for k in range(1 + i % 3)]
    for k in range(20):
        for side in "pq":
            with open(os.path.join(out, f"{i}_{k}_{side}.json"), "w") as f:
                f.write(shape(seed, 6 + i % 7, sizes))
            seed += 1
def shifted(text, dx):
    part = json.loads(text)
    move = lambda L: [[round(x + dx, 6), y] for x, y in L]
    return {"polygon": move(part["polygon"]), "holes": [move(h) for h in part["holes"]]}
for i in range(part_pairs):
    parts = 2 + i % 2
    for k in range(20):
        for side in "pq":
            rng = random.Random(seed)
            comps = []
            for j in range(parts):
                sizes = [3 + (i + j + h) % 4 for h in range((i + j) % 3)]
                comps.append(shifted(shape(seed * 7 + j, 5 + (i + j) % 5, sizes),
                                     2.6 * j + rng.uniform(-0.2, 0.2)))
            with open(os.path.join(out, f"parts{i}_{k}_{side}.json"), "w") as f:
                json.dump({"version": 3, "components": comps}, f)
            seed += 1
PY
}

# run NAME SOURCE TARGET [STAGES]: ct-triangulate, then with STAGES "refine" also ct-refine and
# ct-eval, with "interp" also arap-interp; appends a row to $work/rows.tsv.
run() {
  local name="$1" src="$2" tgt="$3" stages="${4:-}" w="$work/$1" rc=0
  "$tool" "$src" "$tgt" -o "$w.json" --report "$w.report.json" 2>"$w.err" || rc=$?
  if ((rc == 3)); then return 3; fi
  if ((rc != 0)) || ! "$check" mesh "$w.json" >/dev/null 2>&1; then
    printf '%s\tFAIL\t%s\n' "$name" "$(head -1 "$w.err")" >>"$work/rows.tsv"
    return 1
  fi
  if [[ -z "$stages" ]]; then
    printf '%s\tok\t%s\n' "$name" "$w" >>"$work/rows.tsv"
    return 0
  fi
  if ! "$bin/ct-refine" "$w.json" -o "$w.refined.json" --report "$w.refine.json" 2>"$w.err" ||
    ! "$check" mesh "$w.refined.json" >/dev/null 2>&1 ||
    ! "$bin/ct-eval" "$w.refined.json" -o "$w.eval.json" 2>"$w.err"; then
    printf '%s\tFAIL ct-refine\t%s\n' "$name" "$(head -1 "$w.err")" >>"$work/rows.tsv"
    return 1
  fi
  if [[ "$stages" == interp ]]; then
    "$bin/arap-interp" "$w.refined.json" --frames 101 --ease smoothstep -o /dev/null \
      --report "$w.interp.json" 2>"$w.err" || {
      printf '%s\tFAIL arap-interp\t%s\n' "$name" "$(head -1 "$w.err")" >>"$work/rows.tsv"
      return 1
    }
  fi
  printf '%s\tok\t%s\n' "$name" "$w" >>"$work/rows.tsv"
}

: >"$work/rows.tsv"
failed=0
P="$root/testdata/polygons"
S="$root/testdata/silhouettes"
run frame-ring "$P/frame_hole.json" "$P/ring_hole.json" interp || failed=1
run two-holes "$P/two_holes_a.json" "$P/two_holes_b.json" interp || failed=1
run ring-frame-png "$S/ring.png" "$S/frame.png" interp || failed=1
mkdir -p "$work/shapes"
shapes "$seed" "$pairs" "$work/shapes" "$part_pairs"
run big-200 "$work/shapes/big_p.json" "$work/shapes/big_q.json" interp || failed=1
run frame-square-disc-ring "$P/frame_and_square.json" "$P/disc_and_ring.json" interp || failed=1
run discs-blocks-png "$S/discs.png" "$S/blocks.png" interp || failed=1
redraws=0
for ((i = 0; i < pairs; ++i)); do
  for ((k = 0; k < 20; ++k)); do
    rc=0
    stages=""
    ((i < refined)) && stages=refine
    run "random-$i" "$work/shapes/${i}_${k}_p.json" "$work/shapes/${i}_${k}_q.json" $stages || rc=$?
    if ((rc == 3)); then redraws=$((redraws + 1)); continue; fi
    if ((rc != 0)); then failed=1; fi
    break
  done
done
for ((i = 0; i < part_pairs; ++i)); do
  for ((k = 0; k < 20; ++k)); do
    rc=0
    stages=""
    ((i < refined)) && stages=refine
    run "parts-$i" "$work/shapes/parts${i}_${k}_p.json" "$work/shapes/parts${i}_${k}_q.json" \
      $stages || rc=$?
    if ((rc == 3)); then redraws=$((redraws + 1)); continue; fi
    if ((rc != 0)); then failed=1; fi
    break
  done
done

python3 - "$work/rows.tsv" "$redraws" <<'PY'
import json, os, sys
def load(w, what):
    f = f"{w}.{what}.json"
    return json.load(open(f)) if os.path.exists(f) else None
def row(r):
    if r[1] != "ok": return r
    w = r[2]
    rep, ref, ev, ip = load(w, "report"), load(w, "refine"), load(w, "eval"), load(w, "interp")
    s = rep.get("stats", {})
    out = [r[0], "ok", rep.get("holes", 0), rep["vertices"], rep["steiner_points"],
           s.get("straight_cuts", 0), s.get("link_cuts", 0), s.get("cut_steiner", 0),
           "%.2f" % rep["source"]["min_angle"], "%.2f" % rep["target"]["min_angle"],
           "%.3f" % rep["seconds"]]
    if ev is None: return out + ["-"] * 6
    goal = [min(20.0, ev[m]["corner_limit"]) for m in ("source", "target")]
    reached = all(ev[m]["min_angle"] >= g - 1e-9 for m, g in zip(("source", "target"), goal))
    return out + [ev["vertices"], "%.2f" % ev["source"]["min_angle"],
                  "%.2f" % ev["target"]["min_angle"], "yes" if reached else "no",
                  "%.3f" % ref["seconds"], ip["summary"]["max_inverted"] if ip else "-"]
rows = [row(l.rstrip("\n").split("\t")) for l in open(sys.argv[1]) if l.strip()]
print("pair\tstatus\tholes\tvertices\tsteiner\tstraight_cuts\tlink_cuts\tcut_steiner\t"
      "source_min_angle\ttarget_min_angle\tseconds\trefined_vertices\trefined_source_min\t"
      "refined_target_min\treached\trefine_seconds\tmax_inverted")
fixed = [r for r in rows if not r[0].startswith(("random-", "parts-"))]
for r in fixed: print("\t".join(str(v) for v in r))
def totals(rows, what):
    ok = [r for r in rows if r[1] == "ok"]
    n = len(rows)
    def mean(i, ok=ok): return sum(float(r[i]) for r in ok) / max(1, len(ok))
    cuts = sum(int(r[5]) + int(r[6]) for r in ok)
    link = sum(int(r[6]) for r in ok)
    tri_ok = len(ok) + sum(1 for r in rows if r[1] == "FAIL ct-refine")
    print(f"{what}: {n}, valid meshes: {tri_ok} ({100.0 * tri_ok / max(1, n):.1f}%)")
    print(f"cuts: {cuts}, link cuts: {link} ({100.0 * link / max(1, cuts):.1f}%), "
          f"mean Steiner points per pair: {mean(4):.2f} (on cuts {mean(7):.2f})")
    print(f"mean min angle: source {mean(8):.2f} deg, target {mean(9):.2f} deg")
    tried = [r for r in rows if r[1] == "FAIL ct-refine" or (r[1] == "ok" and r[11] != "-")]
    ok = [r for r in tried if r[1] == "ok"]
    reached = sum(1 for r in ok if r[14] == "yes")
    print(f"refined {what}: {len(tried)}, valid after ct-refine: {len(ok)}, "
          f"mean min angle source {mean(12, ok):.2f} deg, target {mean(13, ok):.2f} deg, "
          f"both at min(20, corner limit): {reached} ({100.0 * reached / max(1, len(ok)):.1f}%), "
          f"mean vertices {mean(11, ok):.1f}, mean {mean(15, ok):.3f} s")
    for r in rows:
        if r[1] != "ok": print("FAILED:", "\t".join(str(v) for v in r))
totals([r for r in rows if r[0].startswith("random-")], "random pairs")
print(f"redrawn candidates (both kinds): {sys.argv[2]}")
totals([r for r in rows if r[0].startswith("parts-")], "random pairs of 2 and 3 parts")
PY
exit "$failed"
