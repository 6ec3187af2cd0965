#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# One pair of the batch workflow: ct-triangulate, ct-refine, ct-eval, arap-interp and (optionally)
# morph-render into OUT/, then OUT/status.json, written last, that says how far the chain got.
# A failing tool does not fail this script: its step and its error line go into status.json and
# the summary reports it, so one bad pair never stops the others. A pair that ct-triangulate
# refuses for different topology (exit 3: part or hole counts differ) gets the status
# "topology-mismatch" instead of "failed".
#   pair.sh BIN SOURCE TARGET OUT VERTICES MIN_ANGLE FRAMES RENDER SHEET_FRAMES SIZE
set -uo pipefail
bin=$1 source=$2 target=$3 out=$4 vertices=$5 min_angle=$6 frames=$7 render=$8 sheet_frames=$9
size=${10}
mkdir -p "$out"
rm -f "$out/status.json"
failed_step="" error="" failed_rc=0
declare -A seconds

step() {  # step NAME COMMAND...: runs it unless a step failed already, timing it
  local name=$1
  shift
  [[ -n $failed_step ]] && return
  local start end
  start=$(date +%s.%N)
  "$@" 2>"$out/$name.log" || failed_rc=$?
  if ((failed_rc != 0)); then
    failed_step=$name
    error=$(tail -n 1 "$out/$name.log")
  fi
  end=$(date +%s.%N)
  seconds[$name]=$(python3 -c "print(round($end - $start, 3))")
}

step triangulate "$bin/ct-triangulate" "$source" "$target" --vertices "$vertices" \
  -o "$out/mesh.json" --report "$out/triangulate.json"
step refine "$bin/ct-refine" "$out/mesh.json" --min-angle "$min_angle" -o "$out/refined.json" \
  --report "$out/refine.json"
step evaluate "$bin/ct-eval" "$out/refined.json" -o "$out/eval.json"
step interpolate "$bin/arap-interp" "$out/refined.json" --frames "$frames" -o "$out/frames.json" \
  --report "$out/interp.json"
if [[ $render == True || $render == true || $render == 1 ]]; then
  step render "$bin/morph-render" "$out/frames.json" --size "$size" --sheet "$out/sheet.png" \
    --sheet-frames "$sheet_frames"
fi

times=""
for name in "${!seconds[@]}"; do times+="\"$name\": ${seconds[$name]}, "; done
# ct-triangulate's exit 3 naming a topology mismatch (part or hole counts) is its own status.
mismatch=""
if [[ $failed_step == triangulate ]] && ((failed_rc == 3)) && [[ $error == *"different topology"* ]]; then
  mismatch=1
fi
STATUS_FAILED="$failed_step" STATUS_ERROR="$error" STATUS_TIMES="{${times%, }}" \
STATUS_MISMATCH="$mismatch" \
python3 - "$out" "$source" "$target" <<'PY'
import json, os, sys
out, source, target = sys.argv[1:4]
failed = os.environ["STATUS_FAILED"]
status = {"type": "batch_pair_status", "version": 1,
          "source": source, "target": target,
          "status": ("topology-mismatch" if os.environ["STATUS_MISMATCH"] else "failed")
                    if failed else "ok",
          "failed_step": failed or None,
          "error": os.environ["STATUS_ERROR"] or None,
          "seconds": dict(sorted(json.loads(os.environ["STATUS_TIMES"]).items()))}
tmp = os.path.join(out, ".status.json.tmp")
with open(tmp, "w") as f:
    json.dump(status, f, indent=2)
    f.write("\n")
os.replace(tmp, os.path.join(out, "status.json"))
PY
