#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Evaluates ct-triangulate on shapes with holes (issue 22): seeded random pairs of polygons with
# 1 to 3 holes (holes near each other and near the outer loop, so that straight cuts collide,
# drawn independently in source and target), plus the project's own pairs with holes
# (testdata/polygons/*_hole*.json, testdata/silhouettes/ring.png and frame.png) and one large
# pair (two holes, 200 vertices on every loop: the holes side by side against one above the other).
# Usage: scripts/eval-holes.sh [-n PAIRS] [-s FIRST_SEED] [-k]
#   -n  random pairs (default 100)   -s  first seed (default 10000)   -k  keep the work folder
# A candidate shape the tool refuses as invalid (exit 3: the generator drew a hole touching
# another loop) is redrawn with the next seed and counted as a redraw, not as a failure.
# Prints one row per fixed pair (seconds: triangulation wall time, from the report), then totals
# over the random pairs; exits 1 if any pair that the
# tool accepted fails (exit other than 0 and 3, or a mesh that cli-check refuses).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
pairs=100
seed=10000
keep=0
while getopts "n:s:kh" opt; do
  case "$opt" in
    n) pairs="$OPTARG" ;;
    s) seed="$OPTARG" ;;
    k) keep=1 ;;
    *) sed -n '3,12p' "$0" | sed 's/^# \{0,1\}//'; exit 2 ;;
  esac
done
build="${MORPHKIT_BUILD_DIR:-build}"
[[ "$build" = /* ]] || build="$root/$build"
tool="$build/bin/ct-triangulate"
check="$build/tests/cli/cli-check"
[[ -x "$tool" && -x "$check" ]] || { echo "eval-holes: build first ($tool, $check)" >&2; exit 2; }
work="$(mktemp -d "${TMPDIR:-/tmp}/eval-holes.XXXXXX")"
if ((keep == 0)); then trap 'rm -rf "$work"' EXIT; fi

# shapes FIRST_SEED PAIRS DIR: for each pair i, candidates DIR/i_k_{p,q}.json (k = 0..19), random
# polygons with holes as polygon JSON version 2: 1 + i % 3 holes of 3 + (i / 3 + k) % 4 vertices,
# an outer loop of 6 + i % 7 vertices; source and target drawn independently.
shapes() {
  python3 - "$@" <<'PY'
import math, os, random, sys
first, pairs, out = int(sys.argv[1]), int(sys.argv[2]), sys.argv[3]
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
PY
}

# run NAME SOURCE TARGET: one ct-triangulate run; appends a row to $work/rows.tsv.
run() {
  local name="$1" src="$2" tgt="$3" rc=0
  "$tool" "$src" "$tgt" -o "$work/$name.json" --report "$work/$name.report.json" \
    2>"$work/$name.err" || rc=$?
  if ((rc == 3)); then return 3; fi
  if ((rc != 0)) || ! "$check" mesh "$work/$name.json" >/dev/null 2>&1; then
    printf '%s\tFAIL\t%s\n' "$name" "$(head -1 "$work/$name.err")" >>"$work/rows.tsv"
    return 1
  fi
  printf '%s\tok\t%s\n' "$name" "$work/$name.report.json" >>"$work/rows.tsv"
}

: >"$work/rows.tsv"
failed=0
P="$root/testdata/polygons"
S="$root/testdata/silhouettes"
run frame-ring "$P/frame_hole.json" "$P/ring_hole.json" || failed=1
run two-holes "$P/two_holes_a.json" "$P/two_holes_b.json" || failed=1
run ring-frame-png "$S/ring.png" "$S/frame.png" || failed=1
mkdir -p "$work/shapes"
shapes "$seed" "$pairs" "$work/shapes"
run big-200 "$work/shapes/big_p.json" "$work/shapes/big_q.json" || failed=1
redraws=0
for ((i = 0; i < pairs; ++i)); do
  for ((k = 0; k < 20; ++k)); do
    rc=0
    run "random-$i" "$work/shapes/${i}_${k}_p.json" "$work/shapes/${i}_${k}_q.json" || rc=$?
    if ((rc == 3)); then redraws=$((redraws + 1)); continue; fi
    if ((rc != 0)); then failed=1; fi
    break
  done
done

python3 - "$work/rows.tsv" "$redraws" <<'PY'
import json, sys
def row(r):
    if r[1] != "ok": return r
    rep = json.load(open(r[2]))
    s = rep.get("stats", {})
    return [r[0], "ok", rep.get("holes", 0), rep["vertices"], rep["steiner_points"],
            s.get("straight_cuts", 0), s.get("link_cuts", 0), s.get("cut_steiner", 0),
            "%.2f" % rep["source"]["min_angle"], "%.2f" % rep["target"]["min_angle"],
            "%.3f" % rep["seconds"]]
rows = [row(l.rstrip("\n").split("\t")) for l in open(sys.argv[1]) if l.strip()]
print("pair\tstatus\tholes\tvertices\tsteiner\tstraight_cuts\tlink_cuts\tcut_steiner\t"
      "source_min_angle\ttarget_min_angle\tseconds")
for r in rows[:4]: print("\t".join(str(v) for v in r))
rows = rows[4:]
ok = [r for r in rows if r[1] == "ok"]
n = len(rows)
def mean(i): return sum(float(r[i]) for r in ok) / max(1, len(ok))
cuts = sum(int(r[5]) + int(r[6]) for r in ok)
link = sum(int(r[6]) for r in ok)
print(f"random pairs: {n}, valid meshes: {len(ok)} ({100.0 * len(ok) / max(1, n):.1f}%), "
      f"redrawn candidates: {sys.argv[2]}")
print(f"cuts: {cuts}, link cuts: {link} ({100.0 * link / max(1, cuts):.1f}%), "
      f"mean Steiner points per pair: {mean(4):.2f} (on cuts {mean(7):.2f})")
print(f"mean min angle: source {mean(8):.2f} deg, target {mean(9):.2f} deg")
for r in rows:
    if r[1] != "ok": print("FAILED:", "\t".join(r))
PY
exit "$failed"
