#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# The batch workflow (workflow/Snakefile) on a small generated folder with 2 cores: the summary
# table must agree with the per-pair reports, a failing pair must be reported without stopping
# the others, and a re-run after deleting one pair's outputs must recompute only that pair. Then
# the posture target on two simulated subjects: a model each, evaluated on the held-out take.
#   workflow_test.sh BIN_DIR WORK_DIR     (exit 77: skipped, snakemake is not installed)
set -euo pipefail
bin=$(cd "$1" && pwd)
work=$2
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
if ! command -v snakemake >/dev/null 2>&1; then
  echo "workflow test skipped: snakemake is not installed (scripts/setup.sh installs it)"
  exit 77
fi
rm -rf "$work"
mkdir -p "$work"
work=$(cd "$work" && pwd)
python3 "$root/scripts/make-silhouettes.py" --batch "$work/shapes"
render=false
[[ -x "$bin/morph-render" ]] && render=true
run() {  # run [TARGET] [--config KEY=VALUE...]
  local target=()
  if (($# > 0)) && [[ $1 != -* ]]; then target=("$1"); shift; fi
  if (($# > 0)) && [[ $1 == --config ]]; then shift; fi  # more KEY=VALUE for the one --config
  snakemake "${target[@]}" -s "$root/workflow/Snakefile" --directory "$work" --cores 2 \
    --keep-going --quiet --config silhouettes="$work/shapes" out="$work/out" bin="$bin" \
    render=$render size=128x128 frames=8 "$@" >"$work/snakemake.log" 2>&1 ||
    { cat "$work/snakemake.log"; exit 1; }
}
run
python3 - "$work/out" "$render" <<'PY'
import csv, json, os, sys
out, render = sys.argv[1], sys.argv[2] == "true"
rows = {r["pair"]: r for r in csv.DictReader(open(os.path.join(out, "summary.csv")))}
expected = {f"{c}_{a}__{c}_{b}" for c in ("human", "airplane", "empty", "parts", "mixed")
            for a, b in ((1, 2), (2, 1))}
assert set(rows) == expected, f"pairs in summary.csv: {sorted(rows)}"
for pair, r in rows.items():
    d = os.path.join(out, "pairs", pair)
    status = json.load(open(os.path.join(d, "status.json")))
    assert r["status"] == status["status"], pair
    if pair.startswith("empty"):
        assert r["status"] == "failed" and r["failed_step"] == "triangulate", r
        assert r["error"].startswith("ct-triangulate: error:"), r["error"]
        continue
    if pair.startswith("mixed"):  # a frame of one part against two parts: its own status
        assert r["status"] == "topology-mismatch" and r["failed_step"] == "triangulate", r
        assert "has 1 part but" in r["error"] or "has 2 parts but" in r["error"], r["error"]
        continue
    assert r["status"] == "ok", (pair, r["failed_step"], r["error"])
    ev = json.load(open(os.path.join(d, "eval.json")))
    ref = json.load(open(os.path.join(d, "refine.json")))
    interp = json.load(open(os.path.join(d, "interp.json")))
    for key in ("vertices", "steiner_points", "triangles"):
        assert int(r[key]) == ev[key], (pair, key, r[key], ev[key])
    for side in ("source", "target"):
        assert float(r["min_angle_" + side]) == ev[side]["min_angle"], (pair, side)
        assert float(r["corner_limit_" + side]) == ev[side]["corner_limit"], (pair, side)
    assert r["target_met"] == str(ref["target_met"]), pair
    assert int(r["max_inverted"]) == interp["summary"]["max_inverted"], pair
    assert os.path.exists(os.path.join(d, "sheet.png")) == render, pair
md = open(os.path.join(out, "summary.md")).read()
assert "10 pairs: 6 ok, 2 topology-mismatch, 2 failed." in md, md[:200]
assert os.path.getsize(os.path.join(out, "quality.png")) > 100
print("workflow: summary.csv agrees with the per-pair reports; 6 ok, 2 topology-mismatch, "
      "2 failed as expected")
PY
# Delete one pair's outputs: only that pair (and the summary) is recomputed.
stamp() { for f in "$work"/out/pairs/*/status.json; do echo "$f $(stat -c %Y.%N "$f")"; done; }
before=$(stamp | grep -v human_1__human_2)
sleep 1
rm -rf "$work/out/pairs/human_1__human_2"
run
[[ -f "$work/out/pairs/human_1__human_2/status.json" ]] || { echo "deleted pair not recomputed"; exit 1; }
after=$(stamp | grep -v human_1__human_2)
[[ "$before" == "$after" ]] || { echo "other pairs were recomputed:"; diff <(echo "$before") <(echo "$after"); exit 1; }
echo "workflow: re-run after deleting one pair recomputed only that pair"

for subject in anna bob; do
  mkdir -p "$work/subjects/$subject"
  seed=1
  for take in 1 2 3; do
    motion=walk
    [[ $take == 2 ]] && motion=wave
    "$bin/posture-sim" --motion $motion --seconds 6 --seed $((seed++ + ${#subject} * 10)) \
      -k "$work/subjects/$subject/kinect_take$take.csv" -m "$work/subjects/$subject/mocap_take$take.csv"
  done
done
run posture_all --config subjects="$work/subjects"
python3 - "$work/out/posture" <<'PY'
import json, os, sys
out = sys.argv[1]
md = open(os.path.join(out, "summary.md")).read()
for subject in ("anna", "bob"):
    r = json.load(open(os.path.join(out, subject, "eval.json")))
    corrected, raw = r["inputs"][0]["error_cm"], r["inputs"][1]["error_cm"]
    assert corrected < raw, (subject, corrected, raw)
    assert f"| {subject} | take3 | {r['frames']} | {raw:.2f} | {corrected:.2f} |" in md, md
print("workflow: posture models per subject lower the held-out error; summary agrees")
PY
