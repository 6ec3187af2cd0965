#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Regenerates the seed corpora testdata/fuzz/<target>/seed_* from testdata/ (small copies, CSV
# heads, outputs of the tools in build/bin) for scripts/fuzz.sh. Files named crash_* are regression
# inputs of fixed findings and are kept. Needs a built build/ (MORPHKIT_BUILD_DIR).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/../.."
bin="${MORPHKIT_BUILD_DIR:-build}/bin"
f=testdata/fuzz
for t in fuzz_polygon_json fuzz_compatible_mesh_json fuzz_morph_frames_json fuzz_skeleton_csv \
  fuzz_bvh fuzz_gp_model_json fuzz_gp_model_binary fuzz_silhouette fuzz_triangulation \
  fuzz_calibration_skeleton_json fuzz_asf_amc fuzz_v3d fuzz_kinect_recording \
  fuzz_kinect_joint_map_json; do
  mkdir -p "$f/$t"
  rm -f "$f/$t"/seed_*
done
for s in testdata/pose-deform/{calibration,skeleton_no_posture,bad_skeleton_missing_joint}.json; do
  cp "$s" "$f/fuzz_calibration_skeleton_json/seed_$(basename "$s")"
done
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

for p in testdata/polygons/*.json testdata/ct-triangulate/{bowtie,malformed,repeated_vertex,two_vertices,wrong_type,zero_area}.json; do
  cp "$p" "$f/fuzz_polygon_json/seed_$(basename "$p")"
done
for m in testdata/arap-interp/{bad_degenerate,bad_flipped,bad_mismatched,rect_200,spiral_stick,square_fan,human_airplane}.json \
  testdata/ct-refine/{flipped_triangle,index_out_of_range,not_a_disk,l_notched}.json \
  testdata/pose-deform/posed_frame60.json; do
  cp "$m" "$f/fuzz_compatible_mesh_json/seed_$(basename "$(dirname "$m")")_$(basename "$m")"
done
"$bin/ct-triangulate" testdata/polygons/square.json testdata/polygons/hexagon.json \
  -o "$f/fuzz_compatible_mesh_json/seed_square_hexagon.json" 2>/dev/null || true

"$bin/arap-interp" testdata/arap-interp/square_fan.json --frames 3 \
  -o "$f/fuzz_morph_frames_json/seed_square_fan_3.json"
"$bin/arap-interp" testdata/arap-interp/rect_200.json --frames 2 \
  -o "$f/fuzz_morph_frames_json/seed_rect_200_2.json"

# Skeleton CSVs: the header and a few rows (each bad file keeps its defect near the top or not;
# the fuzzer mutates from there).
"$bin/posture-sim" --motion walk --seconds 0.2 -k "$tmp/k.csv" -m "$tmp/m.csv"
head -n 5 "$tmp/k.csv" >"$f/fuzz_skeleton_csv/seed_kinect.csv"
head -n 5 "$tmp/m.csv" >"$f/fuzz_skeleton_csv/seed_mocap.csv"
for c in testdata/posture/*.csv; do
  head -n 8 "$c" >"$f/fuzz_skeleton_csv/seed_$(basename "$c")"
done

# BVH: a CMU-named skeleton (as in tests/formats/bvh_test.cpp) with 2 frames.
{
  printf 'HIERARCHY\nROOT Hips\n{\n OFFSET 0 0 0\n CHANNELS 6 Xposition Yposition Zposition Zrotation Yrotation Xrotation\n'
  for n in Chest Neck Head; do printf ' JOINT %s\n {\n OFFSET 0 1 0\n CHANNELS 3 Zrotation Yrotation Xrotation\n' "$n"; done
  printf ' End Site\n { OFFSET 0 1 0 }\n }\n }\n }\n'
  for s in Left Right; do
    l=$([[ $s == Left ]] && echo l || echo r)
    sign=$([[ $s == Left ]] && echo "" || echo -)
    printf ' JOINT %sShoulder\n { OFFSET %s1 0 0\n CHANNELS 0\n JOINT %sElbow\n { OFFSET %s1 0 0\n CHANNELS 0\n JOINT %sWrist\n { OFFSET %s1 0 0\n CHANNELS 0\n JOINT %shand\n { OFFSET %s1 0 0\n CHANNELS 0\n End Site\n { OFFSET 0 0 0 }\n }\n }\n }\n }\n' \
      "$s" "$sign" "$s" "$sign" "$s" "$sign" "$l" "$sign"
    printf ' JOINT %sHip\n { OFFSET %s1 0 0\n CHANNELS 0\n JOINT %sKnee\n { OFFSET 0 -1 0\n CHANNELS 0\n JOINT %sAnkle\n { OFFSET 0 -1 0\n CHANNELS 0\n JOINT %sToe\n { OFFSET 0 0 1\n CHANNELS 0\n End Site\n { OFFSET 0 0 1 }\n }\n }\n }\n }\n' \
      "$s" "$sign" "$s" "$s" "$s"
  done
  printf '}\nMOTION\nFrames: 2\nFrame Time: 0.0333333333333333\n0 10 0 0 0 0 0 0 0 0 0 0 0 0 0\n0 10 0 0 90 0 10 0 0 0 5 0 0 0 1\n'
} >"$f/fuzz_bvh/seed_cmu_like.bvh"
for b in ../shared/data/mocap/*/*.bvh; do  # the hierarchy of one real file per skeleton, if present
  [[ -f "$b" ]] || continue
  out="$f/fuzz_bvh/seed_$(basename "$(dirname "$b")").bvh"
  [[ -f "$out" ]] && continue
  awk '/^Frames:/ {print "Frames: 2"; next} /^Frame Time:/ {print; n = 0; motion = 1; next}
       motion {if (n++ < 2) print; next} {print}' "$b" >"$out"
done

# ASF/AMC: the skeleton, a NUL byte, the motion (tests/fuzz/fuzz_asf_amc.cpp); V3D: the tiny clip.
c=testdata/posture/clips
{ cat "$c/tiny.asf"; printf '\000'; cat "$c/tiny.amc"; } >"$f/fuzz_asf_amc/seed_tiny"
{ cat "$c/tiny.asf"; printf '\000'; cat "$c/bad_count.amc"; } >"$f/fuzz_asf_amc/seed_bad_count"
cp "$c/tiny.v3d" "$f/fuzz_v3d/seed_tiny.v3d"
cp "$c/bad_number.v3d" "$f/fuzz_v3d/seed_bad_number.v3d"
# Kinect recordings: a format byte (0 utkinect, 1 msr-action3d, 2 kinect2, 3 azure), then the
# file (tests/fuzz/fuzz_kinect_recording.cpp); joint maps as they are.
r=testdata/skeleton-convert
{ printf '\002'; cat "$r/kinect2.txt"; } >"$f/fuzz_kinect_recording/seed_kinect2"
{ printf '\003'; cat "$r/azure.csv"; } >"$f/fuzz_kinect_recording/seed_azure"
{ printf '\001'; for i in $(seq 20); do echo "0.$i 0.5 2.5 1"; done; } \
  >"$f/fuzz_kinect_recording/seed_msr"
{ printf '\000'; echo -n "1"; for i in $(seq 20); do echo -n " 0.$i 0.5 2.5"; done; echo; } \
  >"$f/fuzz_kinect_recording/seed_utkinect"
for m in "$r"/joint_map*.json; do cp "$m" "$f/fuzz_kinect_joint_map_json/seed_$(basename "$m")"; done

# Posture model: a small model trained on the simulated walk.
"$bin/posture-sim" --motion walk --seconds 2 -k "$tmp/k2.csv" -m "$tmp/m2.csv"
"$bin/posture-train" --pair "$tmp/k2.csv" "$tmp/m2.csv" --regions 1 --samples 4 --nearest 1 \
  -o "$f/fuzz_gp_model_json/seed_walk_small.json"
# The same model in the binary format (converted: --save-model without learning).
"$bin/posture-correct" "$f/fuzz_gp_model_json/seed_walk_small.json" "$tmp/k2.csv" -o /dev/null \
  --save-model "$f/fuzz_gp_model_binary/seed_walk_small.mkgp"

# Images: one option byte (threshold 127, tolerance 1) then the file.
for i in testdata/silhouettes/{airplane.png,human.png,blob.pgm,cross.pgm} \
  testdata/ct-triangulate/{black.pgm,not_an_image.png}; do
  { printf '\003'; cat "$i"; } >"$f/fuzz_silhouette/seed_$(basename "$i")"
done
# A 4 by 3 GIF89a with a 2-colour table (white square in black), LZW min code size 2.
printf '\003GIF89a\004\000\003\000\200\000\000\000\000\000\377\377\377\054\000\000\000\000\004\000\003\000\000\002\004\214\217\251\010\000\073' \
  >"$f/fuzz_silhouette/seed_tiny.gif"

# Triangulation: mode byte, n byte, then per-vertex bytes (see tests/fuzz/fuzz_triangulation.cpp).
python3 - "$f/fuzz_triangulation" <<'PY'
import random, sys
random.seed(10)
out = sys.argv[1]
for mode, n in [(3, 5), (3, 20), (7, 40), (11, 12), (1, 4), (0, 4), (19, 30), (3, 61)]:
    data = bytes([mode, n - 3]) + bytes(random.randrange(256) for _ in range(4 * n))
    open(f"{out}/seed_mode{mode}_n{n}", "wb").write(data)
# raw squares: P = Q = the unit square scaled by 10
sq = [10, 10, 246, 10, 246, 246, 10, 246]
open(f"{out}/seed_raw_square", "wb").write(bytes([0, 1]) + bytes(sq * 2))
PY
du -sh "$f"
