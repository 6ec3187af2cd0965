#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Prints a digest of what the tools write on a fixed set of jobs, one "sha256  file" line per
# output, so that a refactor can show it changes no result: run it before and after and diff.
#   scripts/output-digest.sh [-k] [KIMIA_DIR] > digest.txt
# The jobs: scripts/demo.sh on the bundled pair (12 frames, textured) and scripts/demo-occlusion.sh
# (posture-sim, posture-train, posture-correct, pose-deform, arap-interp, morph-render), then
# ct-triangulate | ct-refine | ct-eval on every 25th Kimia-99 pair of scripts/eval-refine.sh at 64
# vertices and at the native contour (when KIMIA_DIR, default ../shared/data/shapes/kimia99, is
# there). JSON reports are digested without their timing fields (any key containing "second");
# every other file byte for byte, with the name of the (temporary) work folder replaced. Uses $MORPHKIT_BUILD_DIR (default build/) as scripts/setup.sh
# leaves it; -k keeps the outputs (their folder is printed on stderr).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
keep=0
if [[ "${1:-}" == "-k" ]]; then keep=1; shift; fi
dir="${1:-$root/../shared/data/shapes/kimia99}"
build="${MORPHKIT_BUILD_DIR:-build}"
[[ "$build" = /* ]] || build="$root/$build"
export MORPHKIT_BUILD_DIR="$build"
b="$build/bin"
work="$(mktemp -d "${TMPDIR:-/tmp}/output-digest.XXXXXX")"
if ((keep == 0)); then trap 'rm -rf "$work"' EXIT; else echo "output-digest: outputs in $work" >&2; fi

cd "$root"
s=testdata/silhouettes
scripts/demo.sh --pair "$s/human.png" "$s/airplane.png" --source-texture "$s/human_texture.png" \
  --target-texture "$s/airplane_texture.png" --frames 12 --out "$work/demo" >/dev/null
scripts/demo-occlusion.sh --out "$work/occlusion" >/dev/null

if [[ -d "$dir" ]]; then
  mkdir -p "$work/kimia"
  i=0
  for c_d in "4 5" "4 4" "1 8" "3 3"; do
    read -r c d <<<"$c_d"
    for x in 1 4 7 10; do
      for y in 2 6 11; do
        i=$((i + 1))
        ((i % 2 == 0)) || continue
        for n in 64 native; do
          name="$work/kimia/${c}_$x-${d}_$y-$n"
          resample=()
          [[ $n == native ]] || resample=(--vertices "$n")
          "$b/ct-triangulate" "$dir/trainimage${c}_$x.png" "$dir/trainimage${d}_$y.png" \
            "${resample[@]}" -o "$name.mesh.json" --report "$name.tri.json"
          "$b/ct-refine" "$name.mesh.json" -o "$name.refined.json" --report "$name.ref.json"
          "$b/ct-eval" "$name.refined.json" -o "$name.eval.json"
        done
      done
    done
  done
fi

python3 - "$work" <<'PY'
import hashlib, json, os, sys

def strip(v):
    if isinstance(v, dict):
        return {k: strip(x) for k, x in v.items() if "second" not in k}
    if isinstance(v, list):
        return [strip(x) for x in v]
    return v

work = sys.argv[1]
for folder, _, files in sorted(os.walk(work)):
    for f in sorted(files):
        path = os.path.join(folder, f)
        # The work folder's name (a temporary one) stands in the outputs that name their inputs.
        data = open(path, "rb").read().replace(work.encode(), b"WORK")
        if f.endswith(".json"):
            try:
                data = json.dumps(strip(json.loads(data)), sort_keys=True).encode()
            except ValueError:
                pass
        print(hashlib.sha256(data).hexdigest(), os.path.relpath(path, work))
PY
