#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Self-occlusion morphing (thesis ch. 6) on generated data, into out/demo-occlusion/:
#  1. posture-sim draws a calibration silhouette (arms away from the body) and its skeleton;
#  2. ct-triangulate | ct-refine: the calibration shape against the bundled airplane;
#  3. posture-train learns Kinect corrections from simulated walk, wave, turn and reach pairs;
#  4. one pipeline: a new simulated Kinect recording of "reach" (the right hand in front of the
#     belly) | posture-correct | pose-deform (frame 60) | arap-interp | morph-render, with every
#     body part in its own colour, the hand drawn in front of the torso; docs/demo-occlusion-sheet.png
#     is the small copy shown in the README.
#   scripts/demo-occlusion.sh [--out DIR] [--frame K]
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
out=out/demo-occlusion frame=60
while (($# > 0)); do
  case $1 in
    --out) (($# >= 2)) || exit 2; out=$2; shift 2 ;;
    --frame) (($# >= 2)) || exit 2; frame=$2; shift 2 ;;
    -h|--help) sed -n '3,12p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "demo-occlusion: unknown argument $1" >&2; exit 2 ;;
  esac
done
scripts/setup.sh
b="${MORPHKIT_BUILD_DIR:-build}/bin"
mkdir -p "$out"

echo "demo-occlusion: calibration silhouette and skeleton"
"$b/posture-sim" --motion calibrate --seconds 1 --silhouette "$out/calibration.png" \
  --calibration-skeleton "$out/calibration.json"
echo "demo-occlusion: ct-triangulate | ct-refine (calibration shape -> airplane)"
"$b/ct-triangulate" "$out/calibration.png" testdata/silhouettes/airplane.png --vertices 96 \
  | "$b/ct-refine" - --max-edge 8 --min-angle 15 -o "$out/mesh.json" --picture "$out/mesh.png"

echo "demo-occlusion: posture-train on simulated pairs"
: >"$out/pairs.txt"
for m in walk wave turn reach; do
  "$b/posture-sim" --motion "$m" --seconds 20 --seed 1 -k "$out/train_$m.k.csv" \
    -m "$out/train_$m.m.csv"
  echo "train_$m.k.csv train_$m.m.csv" >>"$out/pairs.txt"  # relative to the list
done
"$b/posture-train" --list "$out/pairs.txt" -o "$out/model.json"
"$b/posture-sim" --motion reach --seconds 4 --seed 7 -k "$out/kinect.csv" -m "$out/mocap.csv"

echo "demo-occlusion: posture-correct | pose-deform | arap-interp | morph-render"
"$b/posture-correct" "$out/model.json" "$out/kinect.csv" \
  | "$b/pose-deform" "$out/mesh.json" --skeleton "$out/calibration.json" --posture - \
      --frame "$frame" --report "$out/pose.json" \
  | "$b/arap-interp" - --frames 24 --ease smoothstep | tee "$out/frames.json" \
  | "$b/morph-render" - --color-by part --size 384x384 --sheet "$out/contact_sheet.png" \
      --sheet-frames 8 --sheet-columns 4 -o "$out/frames/frame_%04d.png" --video "$out/morph.gif"
"$b/morph-render" "$out/frames.json" --color-by part --sheet docs/demo-occlusion-sheet.png \
  --sheet-frames 8 --sheet-columns 8 --sheet-cell 120 --png-level 9
echo "demo-occlusion: wrote $out/contact_sheet.png, $out/morph.gif and $out/frames/"
