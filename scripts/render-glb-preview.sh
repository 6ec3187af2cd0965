#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Draws a glTF morph as a web viewer shows it: three.js's GLTFLoader in headless Chromium
# (scripts/glb-preview.html), at the given animation times side by side.
#   scripts/render-glb-preview.sh IN.glb OUT.png --frame WxH [--times S,S,...] [--cell N]
#                                 [--reference FRAME.png]
# --frame: the mesh's pixel frame shown (the silhouettes'); --times: seconds into the animation
# (default 0); --cell: pixels per picture, 160 to 2048 (default 256; headless Chromium draws a
# shorter window only in part); --reference: also print
# "psnr <dB> pixels <n>", the first picture against a morph-render frame of the same size (RGBA,
# `--view image --size NxN`) over the pixels that are opaque in it.
# Needs Debian's chromium and three.js from npm (installed into $MORPHKIT_NPM_DIR, default
# build/npm, when missing); without Chromium it says so and exits 0 (the README picture is made
# by hand, not in CI).
set -euo pipefail
usage() { sed -n 4,6p "$0" | sed 's/^# //'; }
(($# >= 2)) || { usage >&2; exit 2; }
in=$1 out=$2
shift 2
frame="" times=0 cell=256 reference=""
while (($#)); do
  (($# >= 2)) || { usage >&2; exit 2; }
  case $1 in
    --frame) frame=$2 ;;
    --times) times=$2 ;;
    --cell) cell=$2 ;;
    --reference) reference=$2 ;;
    *) usage >&2; exit 2 ;;
  esac
  shift 2
done
[[ $frame =~ ^[0-9]+x[0-9]+$ ]] || { echo "render-glb-preview: --frame WxH is required" >&2; exit 2; }
[[ $cell =~ ^[0-9]+$ ]] && ((cell >= 160 && cell <= 2048)) ||
  { echo "render-glb-preview: --cell must be in 160..2048" >&2; exit 2; }
[[ -f $in ]] || { echo "render-glb-preview: $in: no such file" >&2; exit 3; }
chromium=$(command -v chromium || command -v chromium-browser || true)
if [[ -z $chromium ]]; then
  echo "render-glb-preview: chromium not found (apt-get install chromium): skipped"
  exit 0
fi
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
npm_dir=$(realpath -m "${MORPHKIT_NPM_DIR:-$root/${MORPHKIT_BUILD_DIR:-build}/npm}")
if [[ ! -f $npm_dir/node_modules/three/build/three.module.js ]]; then
  echo "render-glb-preview: installing three.js into $npm_dir/"
  npm install --prefix "$npm_dir" --no-audit --no-fund --loglevel=error three@0.187.0 >/dev/null
fi

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
ln -s "$npm_dir/node_modules/three" "$work/three"
cp "$root/scripts/glb-preview.html" "$work/page.html"
cp "$in" "$work/model.glb"
query="times=$times&cell=$cell&frame=$frame"
[[ -z $reference ]] || { cp "$reference" "$work/reference.png"; query+="&reference=1"; }
count=$(tr ',' '\n' <<<"$times" | wc -l)
flags=(--headless --no-sandbox --use-angle=swiftshader --enable-unsafe-swiftshader
  --allow-file-access-from-files --hide-scrollbars --force-device-scale-factor=1
  --default-background-color=00000000 --window-size=$((cell * count)),"$cell"
  --virtual-time-budget=30000 --user-data-dir="$work/profile")
"$chromium" "${flags[@]}" --enable-logging=stderr --v=0 --screenshot="$work/shot.png" \
  "file://$work/page.html?$query" >"$work/log" 2>&1 || { cat "$work/log" >&2; exit 1; }
result=$(sed -n 's/.*"glb-preview: \([^"]*\)".*/\1/p' "$work/log" | tail -n 1)
case $result in
  ok) ;;
  psnr*) echo "render-glb-preview: $in at t = ${times%%,*} s against $reference: $result" ;;
  *) echo "render-glb-preview: $in: three.js did not draw it: ${result:-no result}" >&2; exit 1 ;;
esac
mv "$work/shot.png" "$out"
