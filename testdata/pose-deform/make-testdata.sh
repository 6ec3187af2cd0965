#!/bin/sh
# Regenerates testdata/pose-deform/ (run from the repository root after building:
# testdata/pose-deform/make-testdata.sh [BUILD_DIR]): a calibration silhouette and skeleton from
# posture-sim, its compatible mesh with the bundled airplane, the "reach" mocap (the right hand
# in front of the belly at frame 60), a calibration mesh with a hole, and bad skeletons for the
# error tests.
set -eu
b=${1:-build}/bin
here=testdata/pose-deform
"$b/posture-sim" --motion calibrate --seconds 0.1 --silhouette "$here/calibration.png" \
  --calibration-skeleton "$here/calibration.json"
# --match arclength: the correspondence this mesh was made with (before features became the default).
"$b/ct-triangulate" "$here/calibration.png" testdata/silhouettes/airplane.png --vertices 96 \
  --match arclength | "$b/ct-refine" - --max-edge 8 -o "$here/mesh.json"
# A calibration shape with a hole (a black window in the torso: pose-deform on a mesh with a
# hole), its mesh against itself; needs python3-pil.
/usr/bin/python3 - "$here" <<'PY'
import sys
from PIL import Image, ImageDraw
here = sys.argv[1]
im = Image.open(f"{here}/calibration.png").convert("L")
ImageDraw.Draw(im).rectangle((120, 68, 136, 88), fill=0)
im.save(f"{here}/calibration_hole.png")
PY
"$b/ct-triangulate" "$here/calibration_hole.png" "$here/calibration_hole.png" --vertices 96 |
  "$b/ct-refine" - --max-edge 8 -o "$here/mesh_hole.json"
tmp=$(mktemp)
trap 'rm -f "$tmp"' EXIT
"$b/posture-sim" --motion reach --seconds 2.1 --seed 3 -k "$tmp" -m "$here/reach.csv"
# A posed mesh (the hand in front of the torso), input of the "already posed" error test.
"$b/pose-deform" "$here/mesh.json" --skeleton "$here/calibration.json" --posture "$here/reach.csv" \
  --frame 60 -o "$here/posed_frame60.json"
python3 - "$here" <<'PY'
import json, sys
here = sys.argv[1]
s = json.load(open(f"{here}/calibration.json"))
# A skeleton of another shape: every joint 40 pixels to the right (the right hand off the body).
off = json.loads(json.dumps(s)); off.pop("image_size")
for j in off["joints"].values(): j[0] += 40
json.dump(off, open(f"{here}/bad_skeleton_off_body.json", "w"), indent=1)
# A joint outside the 256 x 256 picture.
out = json.loads(json.dumps(s)); out["joints"]["HandLeft"] = [-40, 120]
json.dump(out, open(f"{here}/bad_skeleton_outside_image.json", "w"), indent=1)
# No posture: the camera cannot be fitted without --scale and --offset.
flat = json.loads(json.dumps(s)); flat.pop("posture")
json.dump(flat, open(f"{here}/skeleton_no_posture.json", "w"), indent=1)
# A joint missing.
missing = json.loads(json.dumps(s)); missing["joints"].pop("Head")
json.dump(missing, open(f"{here}/bad_skeleton_missing_joint.json", "w"), indent=1)
PY
