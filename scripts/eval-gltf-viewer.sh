#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Does a web viewer show the morph that morph-render draws? arap-interp writes the textured glb
# of the bundled human -> airplane (testdata/arap-interp/human_airplane_png.json, 24 frames) and,
# when ../shared/data is there, the same mesh with two photographs (astronaut.png, chelsea.png
# scaled onto the 128x128 frame); three.js draws it in headless Chromium
# (scripts/render-glb-preview.sh) at frame k's time k/24 s and the PSNR against morph-render's
# frame k (--view image --size 512x512) is printed over the pixels opaque in morph-render's, for
# k = 0, 12 (the middle) and 23. Baseline: the glb with the source image only (a viewer that does
# not morph COLOR_0 shows this), at the middle frame.
# Usage: scripts/eval-gltf-viewer.sh   (needs the tools built, chromium and npm; about 2 minutes)
# ARAP_INTERP=PATH evaluates the glb of another arap-interp build (e.g. a patched one).
set -euo pipefail
cd "$(dirname "$0")/.."
b="${MORPHKIT_BUILD_DIR:-build}/bin"
arap_interp=${ARAP_INTERP:-$b/arap-interp}
command -v chromium >/dev/null || { echo "eval-gltf-viewer: chromium not found: skipped"; exit 0; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
mesh=testdata/arap-interp/human_airplane_png.json
s=testdata/silhouettes
photos=../shared/data/textures
cases=("bundled|$s/human_texture.png|$s/airplane_texture.png")
if [[ -f $photos/astronaut.png && -f $photos/chelsea.png ]]; then
  cases+=("photographs|$photos/astronaut.png|$photos/chelsea.png")
fi
"$b/arap-interp" "$mesh" --frames 24 -o "$tmp/frames.json"
psnr() { sed -n 's/.*psnr \([^ ]*\) pixels \([0-9]*\).*/\1 dB over \2 pixels/p'; }
echo "textures     glb                  frame  t       PSNR three.js vs morph-render"
for c in "${cases[@]}"; do
  IFS='|' read -r name source target <<<"$c"
  look=(--source-image "$source" --target-image "$target" --image-frame 128x128)
  "$arap_interp" "$mesh" --frames 24 "${look[@]}" --gltf "$tmp/both.glb" -o /dev/null
  "$arap_interp" "$mesh" --frames 24 "${look[@]:0:2}" --image-frame 128x128 \
    --gltf "$tmp/source.glb" -o /dev/null
  "$b/morph-render" "$tmp/frames.json" "${look[@]}" --view image --size 512x512 \
    -o "$tmp/$name-%04d.png"
  for k in 0 12 23; do
    t=$(python3 -c "print(repr($k / 24))")
    result=$(scripts/render-glb-preview.sh "$tmp/both.glb" "$tmp/shot.png" --frame 128x128 \
      --cell 512 --times "$t" --reference "$tmp/$name-$(printf %04d $k).png" | psnr)
    printf '%-12s %-20s %5d  %-7.4g %s\n' "$name" "source + target" "$k" "$(python3 -c "print($k / 23)")" "$result"
  done
  result=$(scripts/render-glb-preview.sh "$tmp/source.glb" "$tmp/shot.png" --frame 128x128 \
    --cell 512 --times 0.5 --reference "$tmp/$name-0012.png" | psnr)
  printf '%-12s %-20s %5d  %-7.4g %s\n' "$name" "source only" 12 "$(python3 -c "print(12 / 23)")" "$result"
done
