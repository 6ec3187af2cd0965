#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Installs, builds, and triangulates the bundled human and airplane silhouettes into out/demo/.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
scripts/setup.sh

out=out/demo
mkdir -p "$out"
"${MORPHKIT_BUILD_DIR:-build}/bin/ct-triangulate" \
  testdata/silhouettes/human.png testdata/silhouettes/airplane.png \
  --vertices 40 -o "$out/mesh.json" --obj "$out/" --report "$out/report.json" \
  --picture "$out/meshes.png" --check

python3 - "$out/report.json" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
print(f"demo: human -> airplane: {r['vertices']} vertices ({r['steiner_points']} Steiner points), "
      f"{r['triangles']} triangles, min angle {r['source']['min_angle']:.3g} / "
      f"{r['target']['min_angle']:.3g} degrees")
PY
cat <<EOF2
demo: outputs in $out/
  mesh.json                compatible mesh (docs/formats.md), input of ct-refine and arap-interp
  source.obj, target.obj   the two triangle meshes for Blender or MeshLab
  report.json              quality metrics
  meshes.png               picture of both meshes
EOF2
