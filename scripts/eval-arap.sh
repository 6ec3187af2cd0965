#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Runs arap-interp on the meshes of testdata/arap-interp/ with each rotation method and prints, per
# case and method, the most inverted triangles in any of 101 frames (t = 0, 0.01, ..., 1), the
# smallest angle over all frames (degrees) and the rotation statistics (total |beta| and largest
# jump in radians, triangles moved by 2 pi). Each rotation method is run on plain eq. 4.10
# (--untangle-rounds 0); the last row per case is bfs with untangling, arap-interp's default, and
# its frames coloured by rotation angle (thesis Fig. 4.5) go to out/eval-arap/CASE.png.
# Usage: scripts/eval-arap.sh   (uses the build in $MORPHKIT_BUILD_DIR, default build/, as is)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${MORPHKIT_BUILD_DIR:-$root/build}"
tool="$build/bin/arap-interp"
[[ -x "$tool" ]] || { echo "eval-arap: $tool not built (run scripts/setup.sh)"; exit 1; }
tmp="$(mktemp -d)"
mkdir -p "$root/out/eval-arap"
trap 'rm -rf "$tmp"' EXIT

printf '%-20s %-15s %9s %10s %10s %9s %8s\n' case rotation inverted min_angle total jump changed
for mesh in bar_270 spiral_stick human_airplane human_airplane_png rect_200; do
  for rotation in naive propagate bfs bfs+untangle; do
    rounds=0 picture=()
    if [[ $rotation == bfs+untangle ]]; then
      rounds=12 picture=(--picture "$root/out/eval-arap/$mesh.png")
    fi
    "$tool" "$root/testdata/arap-interp/$mesh.json" --frames 101 --rotation "${rotation%+untangle}" \
      --untangle-rounds $rounds "${picture[@]}" -o /dev/null --report "$tmp/report.json"
    python3 - "$tmp/report.json" "$mesh" "$rotation" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
s, q = r["summary"], r["rotation"]
print(f"{sys.argv[2]:<20} {sys.argv[3]:<15} {s['max_inverted']:>9} {s['min_angle']:>10.3f} "
      f"{q['total']:>10.3f} {q['largest_jump']:>9.3f} {q['changed']:>8}")
PY
  done
done
