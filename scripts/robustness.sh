#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Runs every tool in <build>/bin on a list of bad inputs (malformed files, resource bombs, bad
# options, unwritable outputs) and writes the table docs/robustness.md: per tool and input, the
# exit code, the error line, the time and the peak memory. Tools that are not built are skipped.
# A run that crashes (signal), exceeds 120 s or exits other than 1..4 is marked and makes the
# script exit 1. MORPHKIT_BUILD_DIR (default build) selects the build; OUT (default
# docs/robustness.md) the file written.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
bin="${MORPHKIT_BUILD_DIR:-build}/bin"
out="${OUT:-docs/robustness.md}"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
R=$PWD
D=$R/testdata
P=$R/testdata/posture

# --- bad inputs, generated (the large ones take a few seconds and stay in $work)
python3 - "$work" <<'PY'
import struct, sys, zlib
w = sys.argv[1]
def chunk(kind, data):
    return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))
def png(width, height, rows=None):
    ihdr = struct.pack(">IIBBBBB", width, height, 8, 0, 0, 0, 0)
    if rows is None:
        rows = b"\0" * 16
    return b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", ihdr) + chunk(b"IDAT", zlib.compress(rows, 9)) + chunk(b"IEND", b"")
open(f"{w}/bomb_header.png", "wb").write(png(1000000, 1000000))
# A real decompression bomb: 20000 x 20000 black pixels (400 MB decoded) in a small file.
z = zlib.compressobj(9)
row = b"\0" * 20001
data = b"".join(z.compress(row) for _ in range(20000)) + z.flush()
ihdr = struct.pack(">IIBBBBB", 20000, 20000, 8, 0, 0, 0, 0)
open(f"{w}/bomb_20000x20000.png", "wb").write(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", ihdr) + chunk(b"IDAT", data) + chunk(b"IEND", b""))
open(f"{w}/bomb_header.pgm", "wb").write(b"P5\n100000 100000\n255\n" + b"\0" * 64)
open(f"{w}/bomb_header.bmp", "wb").write(b"BM" + struct.pack("<IHHI", 0, 0, 0, 54) + struct.pack("<IiiHHIIiiII", 40, 60000, 60000, 1, 8, 0, 0, 0, 0, 0, 0) + b"\0" * 64)
open(f"{w}/bomb_header.gif", "wb").write(b"GIF89a" + struct.pack("<HHBBB", 65535, 65535, 0, 0, 0) + b",\0\0\0\0\xff\xff\xff\xff\0\x02\x02D\x01\0;")
open(f"{w}/truncated.png", "wb").write(png(64, 64)[:40])
# A polygon of 300,000 vertices (a circle in 9 MB) and polygons of odd numbers and a valid but huge-coordinate one.
import math
n = 300000
with open(f"{w}/many_vertices.json", "w") as f:
    f.write('{"polygon": [')
    f.write(",".join(f"[{math.cos(2*math.pi*i/n):.9f},{math.sin(2*math.pi*i/n):.9f}]" for i in range(n)))
    f.write("]}")
with open(f"{w}/two_million_vertices.json", "w") as f:  # 12 MB: under the file limit
    f.write('{"polygon": [' + ",".join(["[0,0]"] * 2000000) + "]}")
open(f"{w}/nan_vertex.json", "w").write('{"polygon": [[0, 0], [1, 0], [NaN, 1]]}')
open(f"{w}/overflow_number.json", "w").write('{"polygon": [[0, 0], [1e999, 0], [0, 1]]}')
open(f"{w}/deep_nesting.json", "w").write('{"polygon": ' + "[" * 100000 + "]" * 100000 + "}")
# A skeleton CSV with 2 million columns, and one line of 64 MB without a newline.
with open(f"{w}/million_columns.csv", "w") as f:
    f.write("frame,time," + ",".join(f"c{i}" for i in range(2000000)) + "\n0,0\n")
with open(f"{w}/long_line.csv", "w") as f:
    f.write("frame,time," + "x" * (64 << 20))
# BVH: an unknown channel, a billion frames, joints nested 100000 deep.
bvh_head = "HIERARCHY\nROOT Hips\n{\n OFFSET 0 0 0\n CHANNELS 3 Xposition Yposition Qposition\n}\n"
open(f"{w}/unknown_channel.bvh", "w").write(bvh_head + "MOTION\nFrames: 1\nFrame Time: 0.1\n0 0 0\n")
ok_head = bvh_head.replace("Qposition", "Zposition")
open(f"{w}/billion_frames.bvh", "w").write(ok_head + "MOTION\nFrames: 1000000000\nFrame Time: 0.1\n0 0 0\n")
open(f"{w}/deep_joints.bvh", "w").write("HIERARCHY\nROOT Hips\n{\n" + "JOINT a\n{\n" * 100000 + "}\n" * 100001)
PY
printf '' >"$work/empty.json"
cp "$work/empty.json" "$work/empty.csv"
printf '{"polygon": [[0,0],[1,0]' >"$work/truncated.json"
truncate -s 20M "$work/oversized_polygon.json"
truncate -s 130M "$work/oversized_mesh.json"
truncate -s 300M "$work/oversized_frames.json"
mkdir -p "$work/out"

# --- the runner
rows=()
failures=0
cases=0
run() {  # run TOOL "INPUT DESCRIPTION" ARGS...
  local tool=$1 what=$2
  shift 2
  [[ -x "$bin/$tool" ]] || return 0
  cases=$((cases + 1))
  local rc=0 start end
  start=$(date +%s.%N)
  set +e
  (cd "$work" && exec /usr/bin/time -f '%M' -o "$work/rss" timeout 120 "$R/$bin/$tool" "$@" \
     >"$work/stdout" 2>"$work/stderr")
  rc=$?
  set -e
  end=$(date +%s.%N)
  local rss message seconds verdict=""
  rss=$(tail -n 1 "$work/rss" 2>/dev/null || echo "?")
  [[ "$rss" =~ ^[0-9]+$ ]] && rss="$((rss / 1024)) MB" || rss="?"
  seconds=$(awk -v a="$start" -v b="$end" 'BEGIN { printf "%.2f", b - a }')
  message=$(head -n 1 "$work/stderr" | cut -c1-220 | sed 's/|/\\|/g')
  message=${message//$work\//}
  message=${message//$R\//}
  local lines
  lines=$(wc -l <"$work/stderr")
  if ((rc == 124)); then
    verdict=" **TIMEOUT**"
  elif ((rc > 128)) || grep -q 'Command terminated by signal' "$work/rss" 2>/dev/null; then
    verdict=" **CRASH**"
  elif ((rc < 1 || rc > 4)); then
    verdict=" **unexpected**"
  elif ((lines != 1)); then
    verdict=" **$lines stderr lines**"
  elif [[ -s "$work/stdout" ]]; then
    verdict=" **stdout not empty**"
  fi
  [[ -n "$verdict" ]] && failures=$((failures + 1))
  rows+=("| \`$tool\` | $what | $rc$verdict | \`$message\` | $seconds s | $rss |")
  rm -f "$work/out/"* "$work/out/".??* 2>/dev/null || true
}

M=$D/arap-interp/human_airplane.json
for t in ct-triangulate; do
  run $t "missing file" nope.json $D/polygons/square.json
  run $t "empty file" empty.json $D/polygons/square.json
  run $t "truncated JSON" truncated.json $D/polygons/square.json
  for f in malformed wrong_type bowtie two_vertices repeated_vertex zero_area; do
    run $t "$f.json" "$D/ct-triangulate/$f.json" "$D/polygons/square.json"
  done
  run $t "NaN coordinate" nan_vertex.json "$D/polygons/square.json"
  run $t "number 1e999" overflow_number.json "$D/polygons/square.json"
  run $t "JSON nested 100000 deep" deep_nesting.json "$D/polygons/square.json"
  run $t "polygon of 300,000 vertices" many_vertices.json many_vertices.json
  run $t "polygon of 2 million vertices (12 MB)" two_million_vertices.json two_million_vertices.json
  run $t "20 MB polygon file" oversized_polygon.json "$D/polygons/square.json"
  run $t "unknown extension" "$D/polygons/corpus.txt" "$D/polygons/square.json"
  run $t "empty image file" "$D/ct-triangulate/empty.png" "$D/silhouettes/human.png"
  run $t "not an image" "$D/ct-triangulate/not_an_image.png" "$D/silhouettes/human.png"
  run $t "all-black image" "$D/ct-triangulate/black.pgm" "$D/silhouettes/human.png"
  run $t "truncated PNG" truncated.png "$D/silhouettes/human.png"
  run $t "PNG header 10^6 x 10^6" bomb_header.png "$D/silhouettes/human.png"
  run $t "PNG bomb 20000 x 20000 (small file)" bomb_20000x20000.png "$D/silhouettes/human.png"
  run $t "PGM header 10^5 x 10^5" bomb_header.pgm "$D/silhouettes/human.png"
  run $t "BMP header 60000 x 60000" bomb_header.bmp "$D/silhouettes/human.png"
  run $t "GIF screen 65535 x 65535" bomb_header.gif "$D/silhouettes/human.png"
  run $t "anchors out of range" "$D/polygons/square.json" "$D/polygons/hexagon.json" \
    --anchors "$D/ct-triangulate/anchors_out_of_range.json"
done
for t in ct-refine ct-eval arap-interp; do
  run $t "missing file" nope.json
  run $t "empty file" empty.json
  for f in malformed mismatched_counts index_out_of_range flipped_triangle not_a_disk; do
    run $t "$f.json" "$D/ct-refine/$f.json"
  done
  run $t "a polygon instead of a mesh" "$D/polygons/square.json"
  run $t "130 MB mesh file" oversized_mesh.json
done
for t in ct-triangulate ct-refine ct-eval arap-interp posture-train; do
  case $t in
    ct-triangulate) good=("$D/polygons/square.json" "$D/polygons/hexagon.json") ;;
    posture-train) good=(--pair "$P/walk_kinect.csv" "$P/walk_mocap.csv" --regions 4 --samples 10) ;;
    *) good=("$M") ;;
  esac
  run $t "unknown option" "${good[@]}" -o out/x.json --no-such-option
  run $t "output into a missing folder" "${good[@]}" -o missing/dir/out.json
  run $t "output is a folder" "${good[@]}" -o out
done
run arap-interp "--frames 0" "$M" --frames 0
run arap-interp "--frames 10^9" "$M" --frames 1000000000 -o out/frames.json
for t in posture-train; do
  K=$P/walk_kinect.csv
  run $t "missing CSV" --pair nope.csv "$K" -o out/model.json
  run $t "empty CSV" --pair empty.csv "$K" -o out/model.json
  for f in missing_column duplicated_column unknown_joint nan time_not_increasing field_count short_mocap; do
    [[ ! -f "$P/$f.csv" ]] || run $t "$f.csv" --pair "$K" "$P/$f.csv" --regions 4 --samples 10 \
      -o out/model.json
  done
  run $t "CSV with 2 million columns" --pair "$K" million_columns.csv -o out/model.json
  run $t "CSV line of 64 MB" --pair "$K" long_line.csv -o out/model.json
done
run posture-sim "missing BVH" --bvh nope.bvh -k out/k.csv -m out/m.csv
run posture-sim "BVH: not a BVH" --bvh "$D/polygons/square.json" -k out/k.csv -m out/m.csv
run posture-sim "BVH: unknown channel" --bvh unknown_channel.bvh -k out/k.csv -m out/m.csv
run posture-sim "BVH: 10^9 frames" --bvh billion_frames.bvh -k out/k.csv -m out/m.csv
run posture-sim "BVH: joints nested 100000 deep" --bvh deep_joints.bvh -k out/k.csv -m out/m.csv
printf '1\nroot 0 0 0 0 0 0\n' >"$work/lonely.amc"
run posture-sim "AMC without an .asf beside it" --clip lonely.amc -k out/k.csv -m out/m.csv
run posture-sim "AMC: a value missing" --clip "$P/clips/bad_count.amc" -k out/k.csv -m out/m.csv
run posture-sim "AMC: 10^8 frames after resampling" --clip "$P/clips/tiny.amc" --clip-rate 0.000001 -k out/k.csv -m out/m.csv
run posture-sim "V3D: not a number" --clip "$P/clips/bad_number.v3d" -k out/k.csv -m out/m.csv
run posture-sim "clip: unknown extension" --clip "$D/polygons/square.json" -k out/k.csv -m out/m.csv
S=$D/skeleton-convert
run skeleton-convert "missing recording" nope.txt --from kinect2 -o out/k.csv
run skeleton-convert "kinect2: a field missing" "$S/kinect2_field_count.txt" --from kinect2 -o out/k.csv
run skeleton-convert "azure: inf" "$S/azure_inf.csv" --from azure -o out/k.csv
run skeleton-convert "joint map: unknown joint" "$S/azure.csv" --from azure --joint-map "$S/joint_map_unknown_source.json" -o out/k.csv
run skeleton-convert "joint map: a mesh file" "$S/azure.csv" --from azure --joint-map "$M" -o out/k.csv
run skeleton-convert "azure: 2 million columns" million_columns.csv --from azure -o out/k.csv
run skeleton-convert "msr-action3d: line of 64 MB" long_line.csv --from msr-action3d -o out/k.csv
run skeleton-convert "utkinect: a polygon file" "$D/polygons/square.json" --from utkinect -o out/k.csv
run posture-sim "output into a missing folder" --seconds 1 -k missing/k.csv -m out/m.csv
run posture-sim "--seconds -1" --seconds -1 -k out/k.csv -m out/m.csv
if [[ -f "$P/walk_model.json" ]]; then
  run posture-correct "model: not JSON" "$P/walk_kinect.csv" "$P/walk_kinect.csv"
  run posture-correct "model: a mesh file" "$M" "$P/walk_kinect.csv"
  run posture-correct "missing Kinect CSV" "$P/walk_model.json" nope.csv
  run posture-correct "CSV with 2 million columns" "$P/walk_model.json" million_columns.csv
  run posture-correct "binary model cut short" "$P/truncated_model.mkgp" "$P/walk_kinect.csv"
fi
run posture-eval "missing CSV" nope.csv "$P/walk_mocap.csv"
run posture-eval "CSV with 2 million columns" million_columns.csv "$P/walk_mocap.csv"
run morph-render "mesh instead of frames" "$M" -o out/frames
run morph-render "300 MB frames file" oversized_frames.json -o out/frames
run morph-render "missing frames file" nope.json -o out/frames
run morph-render "--color-by part without parts" "$D/morph-render/human_airplane_frames.json" --color-by part --sheet out/s.png
Q=$D/pose-deform
run pose-deform "no calibration skeleton" "$Q/mesh.json" --posture "$Q/reach.csv" -o out/posed.json
run pose-deform "skeleton of another shape" "$Q/mesh.json" --skeleton "$Q/bad_skeleton_off_body.json" --posture "$Q/reach.csv" -o out/posed.json
run pose-deform "joint outside the image" "$Q/mesh.json" --skeleton "$Q/bad_skeleton_outside_image.json" --posture "$Q/reach.csv" -o out/posed.json
run pose-deform "joint missing" "$Q/mesh.json" --skeleton "$Q/bad_skeleton_missing_joint.json" --posture "$Q/reach.csv" -o out/posed.json
run pose-deform "frame not in the CSV" "$Q/mesh.json" --skeleton "$Q/calibration.json" --posture "$Q/reach.csv" --frame 999 -o out/posed.json
run pose-deform "no posture to fit the camera" "$Q/mesh.json" --skeleton "$Q/skeleton_no_posture.json" --posture "$Q/reach.csv" -o out/posed.json
run pose-deform "already posed mesh" "$Q/posed_frame60.json" --skeleton "$Q/calibration.json" --posture "$Q/reach.csv" -o out/posed.json
run pose-deform "CSV with 2 million columns" "$Q/mesh.json" --skeleton "$Q/calibration.json" --posture million_columns.csv -o out/posed.json
run pose-deform "skeleton: a mesh file" "$Q/mesh.json" --skeleton "$Q/mesh.json" --posture "$Q/reach.csv" -o out/posed.json

{
  echo "# Robustness: bad inputs and what each tool does with them"
  echo
  echo "Generated by \`scripts/robustness.sh\` (do not edit by hand): every tool in \`$bin/\` run"
  echo "on each bad input below, with the exit code (0 ok, 1 failed, 2 usage, 3 bad input, 4 output"
  echo "not written), the first line of stderr, the wall time and the peak memory (max RSS)."
  echo "Bold marks a run that crashed, hung (over 120 s), printed more than one line, or exited"
  echo "outside 1..4. Temporary paths are shown relative to the script's scratch folder."
  echo
  echo "## Limits on untrusted input"
  echo
  echo "| input | limit | where |"
  echo "|---|---|---|"
  echo "| polygon JSON | 16 MiB file, 250,000 vertices | \`formats/json_polygon.h\` |"
  echo "| compatible-mesh JSON | 128 MiB file | \`formats/json_compatible_mesh.h\` |"
  echo "| morph-frames JSON | 256 MiB file | \`formats/json_morph_frames.h\` |"
  echo "| silhouette image | 256 MiB file; 32768 pixels a side, 2^26 (8192 x 8192) in all, checked from the PNG/GIF/BMP/PNM/JPEG header before decoding (no other format is read) | \`formats/silhouette.h\`, \`formats/read_polygon.h\` |"
  echo "| BVH | 500,000 frames in the file and after resampling; joints 256 deep; channels Xposition..Zrotation only | \`formats/bvh.cpp\` |"
  echo "| ASF/AMC, V3D | 500,000 frames in the file and after resampling; ASF: 1,000 bones | \`formats/asf_amc.cpp\`, \`formats/v3d.cpp\` |"
  echo "| Kinect recordings (skeleton-convert) | 64 KiB a line (MSR Action3D, Kinect v2, Azure rows); 1,000,000 frames; joint map JSON 1 MiB | \`formats/joint_rows.cpp\`, \`formats/msr_action3d_skeletons.cpp\`, \`formats/json_kinect_joint_map.cpp\` |"
  echo "| skeleton CSV | 64 KiB a line (so millions of columns are refused before they are held); 1,000,000 rows where the whole file is held (posture-correct streams: no row limit) | \`formats/skeleton_csv_stream.h\`, \`formats/skeleton_csv.h\` |"
  echo "| posture model JSON | 512 MiB file | \`formats/json_gp_model.h\` |"
  echo "| posture model binary (.mkgp) | 512 MiB file; each declared count checked against the bytes left before allocating | \`formats/binary_gp_model.h\` |"
  echo "| calibration-skeleton JSON | 1 MiB file | \`formats/json_calibration_skeleton.h\` |"
  echo
  cat <<'MD'
## Output files

Every output is written to a hidden temporary file beside the target,
`.<name>.tmp.<pid>[.<n>]`, and renamed onto the target only when complete
(`formats/output_file.cpp`). A run that fails removes its temporary file and leaves an existing
target byte-identical. A run that is killed (SIGKILL, SIGXFSZ, power loss) cannot clean up: it may
leave the hidden temporary file, but never a half-written target. `tests/cli/atomic_output.cmake`
checks both for every tool (`ctest -L atomic`).

## Fuzzing and sanitizers

`scripts/fuzz.sh [SECONDS]` runs the libFuzzer targets of `tests/fuzz/` (one per reader and one
for the triangulation) from the seeds in `testdata/fuzz/`; it is not part of CI (the clang build
alone takes longer than the rest of CI). `scripts/sanitize.sh` builds and runs the whole test
suite with AddressSanitizer and UndefinedBehaviorSanitizer; `.ci/run` runs it after the normal
tests and demos, and prints how long each part took.

MD
  echo "## Results ($cases runs, $failures marked)"
  echo
  echo "| tool | bad input | exit code | message | time | memory |"
  echo "|---|---|---|---|---|---|"
  printf '%s\n' "${rows[@]}"
} >"$out"
echo "robustness: $cases runs, $failures marked; table in $out"
((failures == 0))
