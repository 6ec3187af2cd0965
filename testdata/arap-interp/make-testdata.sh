#!/bin/sh
# Regenerates the meshes in testdata/arap-interp/ with ct-triangulate (run from the repository
# root after building: testdata/arap-interp/make-testdata.sh [BUILD_DIR]).
set -eu
build=${1:-build}
here=testdata/arap-interp
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
python3 - "$tmp" <<'PY'
import json, math, sys
out = sys.argv[1]
def save(name, pts):
    with open(f"{out}/{name}.json", "w") as f:
        json.dump({"polygon": [[round(x, 6), round(y, 6)] for x, y in pts]}, f)
# A 10 by 1 bar, 30 samples per long side, and the bar bent through 270 degrees (inner radius 1.5).
n, L, W, inner, turn = 30, 10.0, 1.0, 1.5, math.radians(270)
bar, bent = [], []
for i in range(2 * n):
    x = L * (i if i < n else 2 * n - 1 - i) / (n - 1)
    y = 0.0 if i < n else W
    r, a = inner + W - y, turn * x / L - math.pi / 2
    bar.append((x, y)); bent.append((r * math.cos(a), r * math.sin(a)))
save("bar", bar); save("bar_bent_270", bent)
# Corpus pairs (testdata/polygons/corpus.txt).
cases, name = {}, None
for line in open("testdata/polygons/corpus.txt"):
    w = line.split()
    if not w or w[0].startswith("#"): continue
    if w[0] == "name": name = w[1]; cases[name] = {}
    elif w[0] in ("source", "target"):
        v = list(map(float, w[1:])); cases[name][w[0]] = list(zip(v[0::2], v[1::2]))
for case in ("spiral_vs_stick", "human_vs_airplane"):
    save(case + "_source", cases[case]["source"]); save(case + "_target", cases[case]["target"])
# A square turned by 200 degrees about its centre (shape rotation beyond pi).
sq = [(0, 0), (2, 0), (2, 1), (0, 1)]
c, s = math.cos(math.radians(200)), math.sin(math.radians(200))
save("rect", sq); save("rect_turned_200", [(c * (x - 1) - s * (y - 0.5), s * (x - 1) + c * (y - 0.5)) for x, y in sq])
PY
ct="$build/bin/ct-triangulate"
"$ct" "$tmp/bar.json" "$tmp/bar_bent_270.json" -o "$here/bar_270.json"
"$ct" "$tmp/spiral_vs_stick_source.json" "$tmp/spiral_vs_stick_target.json" -o "$here/spiral_stick.json"
"$ct" "$tmp/human_vs_airplane_source.json" "$tmp/human_vs_airplane_target.json" -o "$here/human_airplane.json"
"$ct" "$tmp/rect.json" "$tmp/rect_turned_200.json" -o "$here/rect_200.json"
# --match arclength: the correspondence this mesh was made with (before features became the default).
"$ct" testdata/silhouettes/human.png testdata/silhouettes/airplane.png --vertices 64 \
  --match arclength -o "$here/human_airplane_png.json"
# A ring against a square frame (one hole each, issue 22), from the silhouettes; the warnings
# name the specks that --min-area drops.
"$ct" testdata/silhouettes/ring.png testdata/silhouettes/frame.png -o "$here/ring_frame_png.json" 2>/dev/null
# Two parts each (a ring and a disc to a frame and a square, issue 22).
"$ct" testdata/silhouettes/discs.png testdata/silhouettes/blocks.png -o "$here/discs_blocks_png.json"
# A keyframe sequence of three polygons (issue 23), and the frames of the two-shape pair as
# arap-interp wrote them before keyframes (the bytes K = 2 must keep).
"$ct" testdata/polygons/comb.json testdata/polygons/star.json testdata/polygons/hexagon.json \
  -o "$here/keyframes_polygons.json"
"$build/bin/arap-interp" "$here/human_airplane_png.json" --frames 5 \
  -o "$here/human_airplane_png.frames.json"
# square_fan.json and bad_*.json are hand-written (bad_*: one defect each, see their names).
