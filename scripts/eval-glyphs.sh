#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Evaluates the silhouette path on real shapes with holes (issue 22): glyph masks rendered from
# Debian's DejaVu fonts (fonts-dejavu-core, with python3-pil; both installed by apt-get when
# missing and run as root), paired across fonts and letters of the same topology, plus the ring
# against the square frame (testdata/silhouettes). Each pair goes through ct-triangulate, then
# ct-refine (defaults: --min-angle 20), then ct-eval; the masks stay in the work folder.
# Usage: scripts/eval-glyphs.sh [-k] [-w DIR]
#   -k  keep the work folder   -w  work folder (default: a new temporary one; implies -k)
# Report part (fixed before any tuning): one row per pair, then the share of pairs with a valid
# mesh after ct-triangulate and after ct-refine, and the share whose refined meshes both reach
# min(20 degrees, that mesh's corner limit) (ct-eval's min_angle and corner_limit). Glyphs of
# several parts (i, j, %) run like the others (each part with its matched part); a topology
# refusal (exit 3, different part or hole counts) is its own status.
# Exits 1 if an accepted pair fails (a tool error, or an invalid mesh).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
keep=0
work=""
while getopts "kw:h" opt; do
  case "$opt" in
    k) keep=1 ;;
    w) work="$OPTARG"; keep=1 ;;
    *) sed -n '3,15p' "$0" | sed 's/^# \{0,1\}//'; exit 2 ;;
  esac
done
source "$root/scripts/lib/eval-common.sh"
check="$build/tests/cli/cli-check"
eval_require eval-glyphs "$bin/ct-triangulate" "$bin/ct-refine" "$bin/ct-eval" "$check"
fonts=/usr/share/fonts/truetype/dejavu
if [[ ! -f "$fonts/DejaVuSans.ttf" ]] || ! /usr/bin/python3 -c "import PIL" 2>/dev/null; then
  if [[ "$(id -u)" == 0 ]] && command -v apt-get >/dev/null; then
    DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends \
      fonts-dejavu-core python3-pil >/dev/null
  else
    echo "eval-glyphs: needs fonts-dejavu-core and python3-pil (apt-get install them)" >&2
    exit 2
  fi
fi
eval_work eval-glyphs "$keep" "$work"
mkdir -p "$work/masks"

# Glyph masks: 128 x 128, white glyph on black, the glyph's ink box centred and scaled to 96 px
# tall, thresholded at half grey. File names FONT_CODE.png (CODE: the character's code point).
/usr/bin/python3 - "$fonts" "$work/masks" <<'PY'
import os, sys
from PIL import Image, ImageDraw, ImageFont
fonts, out = sys.argv[1], sys.argv[2]
faces = ["DejaVuSans", "DejaVuSans-Bold", "DejaVuSerif", "DejaVuSerif-Bold", "DejaVuSansMono",
         "DejaVuSansMono-Bold"]
for face in faces:
    for ch in "ABOQRaeij8%":
        font = ImageFont.truetype(os.path.join(fonts, face + ".ttf"), 400)
        big = Image.new("L", (600, 600), 0)
        ImageDraw.Draw(big).text((100, 50), ch, fill=255, font=font)
        box = big.getbbox()
        glyph = big.crop(box)
        scale = 96.0 / max(glyph.size[1], glyph.size[0])
        glyph = glyph.resize((max(1, round(glyph.size[0] * scale)),
                              max(1, round(glyph.size[1] * scale))), Image.LANCZOS)
        mask = Image.new("L", (128, 128), 0)
        mask.paste(glyph, ((128 - glyph.size[0]) // 2, (128 - glyph.size[1]) // 2))
        mask = mask.point(lambda v: 255 if v >= 128 else 0)
        mask.save(os.path.join(out, "%s_%d.png" % (face, ord(ch))))
PY

# The pairs: each letter pair in five font pairs (the same font for different letters).
font_pairs=("DejaVuSans DejaVuSerif" "DejaVuSans-Bold DejaVuSansMono" "DejaVuSerif-Bold DejaVuSans"
  "DejaVuSansMono-Bold DejaVuSerif-Bold" "DejaVuSans DejaVuSans")
letter_pairs=("A R" "B 8" "O Q" "a e" "i j" "% %")
: >"$work/rows.tsv"
failed=0
# run NAME SOURCE TARGET: ct-triangulate, ct-refine, ct-eval of the refined mesh; one row.
run() {
  local name="$1" src="$2" tgt="$3" d="$work/$1" rc=0
  mkdir -p "$d"
  "$bin/ct-triangulate" "$src" "$tgt" -o "$d/mesh.json" --report "$d/tri.json" 2>"$d/tri.err" || rc=$?
  if grep -q "several parts are not supported" "$d/tri.err"; then
    printf '%s\tskipped: several parts\n' "$name" >>"$work/rows.tsv"; return 0
  fi
  if ((rc == 3)) && grep -q "different topology" "$d/tri.err"; then
    printf '%s\trefused: %s\n' "$name" "$(head -1 "$d/tri.err" | sed 's/.*error: //')" >>"$work/rows.tsv"
    return 0
  fi
  if ((rc != 0)) || ! "$check" mesh "$d/mesh.json" >/dev/null 2>&1; then
    printf '%s\tFAIL ct-triangulate\t%s\n' "$name" "$(head -1 "$d/tri.err")" >>"$work/rows.tsv"
    return 1
  fi
  rc=0
  "$bin/ct-refine" "$d/mesh.json" -o "$d/refined.json" --report "$d/ref.json" 2>"$d/ref.err" || rc=$?
  if ((rc != 0)) || ! "$check" mesh "$d/refined.json" >/dev/null 2>&1; then
    printf '%s\tFAIL ct-refine\t%s\n' "$name" "$(head -1 "$d/ref.err")" >>"$work/rows.tsv"
    return 1
  fi
  "$bin/ct-eval" "$d/mesh.json" -o "$d/eval_tri.json"
  "$bin/ct-eval" "$d/refined.json" -o "$d/eval_ref.json"
  printf '%s\tok\t%s\n' "$name" "$d" >>"$work/rows.tsv"
}
for lp in "${letter_pairs[@]}"; do
  read -r l1 l2 <<<"$lp"
  for fp in "${font_pairs[@]}"; do
    read -r f1 f2 <<<"$fp"
    [[ "$l1" == "$l2" && "$f1" == "$f2" ]] && continue
    c1=$(printf '%d' "'$l1") c2=$(printf '%d' "'$l2")
    run "$l1-$l2:${f1#DejaVu}-${f2#DejaVu}" "$work/masks/${f1}_$c1.png" \
      "$work/masks/${f2}_$c2.png" || failed=1
  done
done
run "ring-frame" "$root/testdata/silhouettes/ring.png" "$root/testdata/silhouettes/frame.png" ||
  failed=1

python3 - "$work/rows.tsv" <<'PY'
import json, os, sys
rows = [l.rstrip("\n").split("\t") for l in open(sys.argv[1]) if l.strip()]
print("| pair | parts | holes | status | vertices | Steiner after refine | min angle source / "
      "target (corner limit) | reached |")
print("|---|---|---|---|---|---|---|---|")
n = ok = reached = skipped = refused = 0
for r in rows:
    name, status = r[0], r[1]
    if status.startswith("skipped"):
        skipped += 1
        print(f"| {name} | | | {status} | | | | |")
        continue
    n += 1
    if status.startswith("refused"):
        refused += 1
        print(f"| {name} | | | {status} | | | | |")
        continue
    if status != "ok":
        print(f"| {name} | | | {status}: {r[2] if len(r) > 2 else ''} | | | | |")
        continue
    ok += 1
    d = r[2]
    tri = json.load(open(os.path.join(d, "tri.json")))
    e = json.load(open(os.path.join(d, "eval_ref.json")))
    goal = [min(20.0, e[s]["corner_limit"]) for s in ("source", "target")]
    hit = all(e[s]["min_angle"] >= g - 1e-9 for s, g in zip(("source", "target"), goal))
    reached += hit
    print(f"| {name} | {tri.get('parts', 1)} | {tri.get('holes', 0)} | ok | {e['vertices']} | {e['steiner_points']} | "
          f"{e['source']['min_angle']:.2f} ({e['source']['corner_limit']:.1f}) / "
          f"{e['target']['min_angle']:.2f} ({e['target']['corner_limit']:.1f}) | "
          f"{'yes' if hit else 'no'} |")
print()
print(f"pairs run: {n} (skipped, several parts: {skipped}); topology refused: {refused}")
valid = n - refused
tri_ok = ok + sum(1 for r in rows if r[1] == "FAIL ct-refine")
print(f"valid after ct-triangulate: {tri_ok} of {valid}; after ct-refine: {ok} of {valid}")
print(f"both meshes reach min(20, corner limit) after ct-refine: {reached} of {ok} "
      f"({100.0 * reached / max(1, ok):.1f}%)")
PY
exit "$failed"
