#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Installs, builds, and runs the whole chain on the bundled human and airplane silhouettes:
# ct-triangulate, ct-refine, arap-interp and morph-render with the bundled textures, into
# out/demo/ (frames, contact sheet, GIF, glTF, reports and pictures).
#   scripts/demo.sh
#   scripts/demo.sh --pair A.png B.png [--texture T.png | --source-texture S.png --target-texture T.png]
#                   [--out DIR] [--vertices N] [--frames N] [--sheet FILE.png]
# With --pair, any two silhouettes (white on black, e.g. ../shared/data/shapes/kimia99/*.png;
# shapes with holes too, e.g. testdata/silhouettes/ring.png frame.png); textures of another size
# are scaled onto the silhouettes' pixel frame; without a texture the frames are coloured by
# rotation angle. --sheet: also the small one-row contact sheet (for the bundled pair:
# docs/demo-sheet.png).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
usage() { sed -n '3,13p' "$0" | sed 's/^# \{0,1\}//'; }

source_shape=testdata/silhouettes/human.png target_shape=testdata/silhouettes/airplane.png
source_texture=testdata/silhouettes/human_texture.png
target_texture=testdata/silhouettes/airplane_texture.png
out=out/demo vertices=64 frames=48 small_sheet=docs/demo-sheet.png
while (($# > 0)); do
  case $1 in
    --pair) (($# >= 3)) || { usage >&2; exit 2; }
      source_shape=$2 target_shape=$3 source_texture="" target_texture="" small_sheet=""; shift 3 ;;
    --sheet) (($# >= 2)) || { usage >&2; exit 2; }; small_sheet=$2; shift 2 ;;
    --texture) (($# >= 2)) || { usage >&2; exit 2; }; source_texture=$2 target_texture=$2; shift 2 ;;
    --source-texture) (($# >= 2)) || { usage >&2; exit 2; }; source_texture=$2; shift 2 ;;
    --target-texture) (($# >= 2)) || { usage >&2; exit 2; }; target_texture=$2; shift 2 ;;
    --out) (($# >= 2)) || { usage >&2; exit 2; }; out=$2; shift 2 ;;
    --vertices) (($# >= 2)) || { usage >&2; exit 2; }; vertices=$2; shift 2 ;;
    --frames) (($# >= 2)) || { usage >&2; exit 2; }; frames=$2; shift 2 ;;
    -h|--help) usage; exit 0 ;;
    *) echo "demo: unknown argument $1" >&2; usage >&2; exit 2 ;;
  esac
done
for f in "$source_shape" "$target_shape" $source_texture $target_texture; do
  [[ -r $f ]] || { echo "demo: $f: cannot read it" >&2; exit 3; }
done

scripts/setup.sh
b="${MORPHKIT_BUILD_DIR:-build}/bin"
mkdir -p "$out"
rm -rf "$out/frames"
mkdir -p "$out/frames"

# The silhouettes' pixel frame, onto which textures of another size are scaled.
frame=$(python3 - "$source_shape" <<'PY'
import struct, sys
data = open(sys.argv[1], "rb").read(64)
if data[:8] == b"\x89PNG\r\n\x1a\n":
    w, h = struct.unpack(">II", data[16:24])
else:  # PGM: magic, width, height (comments skipped)
    words = [w for line in data.decode("latin-1").splitlines() if not line.startswith("#")
             for w in line.split()]
    w, h = int(words[1]), int(words[2])
print(f"{w}x{h}")
PY
)
textures=()
if [[ -n $source_texture ]]; then
  textures=(--source-image "$source_texture" --target-image "${target_texture:-$source_texture}"
            --image-frame "$frame")
fi
echo "demo: ct-triangulate $source_shape $target_shape"
"$b/ct-triangulate" "$source_shape" "$target_shape" --vertices "$vertices" -o "$out/mesh.json" \
  --obj "$out/" "${textures[@]}" --report "$out/triangulate.json" --picture "$out/meshes.png" \
  --check
echo "demo: ct-refine"
"$b/ct-refine" "$out/mesh.json" -o "$out/refined.json" --report "$out/refine.json" \
  --picture "$out/refined.png"
echo "demo: arap-interp ($frames frames)"
"$b/arap-interp" "$out/refined.json" --frames "$frames" --ease smoothstep -o "$out/frames.json" \
  --report "$out/interp.json" --gltf "$out/morph.glb" "${textures[@]}" \
  --picture "$out/rotations.png"

look=(--color-by rotation)
((${#textures[@]} == 0)) || look=("${textures[@]}")
echo "demo: morph-render (${look[*]})"
"$b/morph-render" "$out/frames.json" "${look[@]}" --size 512x512 -o "$out/frames/frame_%04d.png" \
  --sheet "$out/contact_sheet.png" --sheet-frames 8 --sheet-columns 4 --video "$out/morph.gif"
if [[ -n $small_sheet ]]; then  # the small copy shown in the README
  "$b/morph-render" "$out/frames.json" "${look[@]}" --sheet "$small_sheet" --sheet-frames 8 \
    --sheet-columns 8 --sheet-cell 120 --png-level 9
fi

python3 - "$out" <<'PY'
import json, sys
out = sys.argv[1]
t, r, i = (json.load(open(f"{out}/{n}.json")) for n in ("triangulate", "refine", "interp"))
print(f"demo: {t['vertices']} vertices ({t['steiner_points']} Steiner points), {t['triangles']} "
      f"triangles; smallest angle {min(t['source']['min_angle'], t['target']['min_angle']):.3g} "
      f"degrees, after ct-refine {min(r['source']['min_angle'], r['target']['min_angle']):.3g} "
      f"with {r['vertices']} vertices; {len(i['frames'])} frames, at most "
      f"{i['summary']['max_inverted']} inverted triangles in a frame")
PY
cat <<EOF2
demo: outputs in $out/
  contact_sheet.png        8 frames of the morph with their t
  frames/frame_NNNN.png    every frame (RGBA, 512x512); morph.gif the same as a GIF
  morph.glb                glTF 2.0 morph animation, textured (Blender, three.js, any viewer)
  mesh.json, refined.json  compatible meshes (docs/formats.md); source.obj, target.obj (y up, textured)
  frames.json              morph-frames JSON
  meshes.png, refined.png, rotations.png   pictures of the meshes and rotation angles
  triangulate.json, refine.json, interp.json   reports
EOF2
