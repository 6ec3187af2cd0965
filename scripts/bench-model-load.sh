#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# How long posture-correct takes to load its model, JSON against binary (.mkgp). Trains once a
# model on 2,160 simulated frames (walk, wave and turn, 24 s each; Q = 30, S = 50) into WORK
# (default build/bench-model-load; kept for the next run), writes it in both formats, then prints
# per format the file size, the load time (posture-correct on a 1-frame stream: process start,
# model read and one frame) and the frames per second on a 300-frame stream, load included, the
# best of RUNS (default 5) runs each, in wall and in CPU time (user + sys; on a loaded machine the
# wall time mostly measures the wait for a core). Fails if the two models correct differently.
# Usage: scripts/bench-model-load.sh [WORK]; POSTURE_CORRECT=path times another executable.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
build="${MORPHKIT_BUILD_DIR:-build}"
bin="$build/bin"
work="${1:-$build/bench-model-load}"
runs="${RUNS:-5}"
correct="${POSTURE_CORRECT:-$bin/posture-correct}"
mkdir -p "$work"

if [[ ! -f "$work/model.json" || ! -f "$work/model.mkgp" ]]; then
  list="$work/pairs.txt"
  : >"$list"
  seed=1
  for motion in walk wave turn; do
    "$bin/posture-sim" --motion "$motion" --seconds 24 --seed "$seed" \
      -k "$work/train_${motion}_k.csv" -m "$work/train_${motion}_m.csv"
    echo "train_${motion}_k.csv train_${motion}_m.csv" >>"$list"
    seed=$((seed + 1))
  done
  echo "bench-model-load: training on $(($(cat "$work"/train_*_k.csv | wc -l) - 3)) frames"
  "$bin/posture-train" --list "$list" -o "$work/model.json"
  # The same model in binary, converted without learning.
  "$bin/posture-correct" "$work/model.json" "$work/train_walk_k.csv" -o /dev/null \
    --save-model "$work/model.mkgp"
fi
if [[ ! -f "$work/small.csv" ]]; then
  "$bin/posture-sim" --motion walk --seconds 10 --seed 9 -k "$work/small.csv" -m "$work/small_m.csv"
  head -n 2 "$work/small.csv" >"$work/one.csv"
fi
frames=$(($(wc -l <"$work/small.csv") - 1))

# The best wall time and the best CPU time (user + sys) of $runs runs, in ms: "WALL CPU". The CPU
# time matters on a shared machine, where waiting for a core inflates the wall time.
best_ms() {
  local TIMEFORMAT='%3R %3U %3S' wall=-1 cpu=-1 r u s
  for ((i = 0; i < runs; i++)); do
    read -r r u s < <({ time "$@" >/dev/null 2>&1; } 2>&1)
    wall=$(awk -v a="$wall" -v b="$r" 'BEGIN { print (a < 0 || b * 1000 < a) ? b * 1000 : a }')
    cpu=$(awk -v a="$cpu" -v b="$u" -v c="$s" \
      'BEGIN { t = (b + c) * 1000; print (a < 0 || t < a) ? t : a }')
  done
  echo "$wall $cpu"
}

echo "bench-model-load: $correct, best of $runs runs; load = a 1-frame stream (process start," \
  "model read, one frame); run = $frames frames, load included"
printf '%-6s %7s %14s %14s %14s %14s\n' model MB "load ms wall" "load ms cpu" "frames/s wall" \
  "frames/s cpu"
for f in json mkgp; do
  m="$work/model.$f"
  read -r load_wall load_cpu < <(best_ms "$correct" "$m" "$work/one.csv")
  read -r run_wall run_cpu < <(best_ms "$correct" "$m" "$work/small.csv")
  awk -v f="$f" -v b="$(stat -c %s "$m")" -v lw="$load_wall" -v lc="$load_cpu" \
    -v rw="$run_wall" -v rc="$run_cpu" -v n="$frames" 'BEGIN {
      printf "%-6s %7.1f %14.0f %14.0f %14.0f %14.0f\n", f, b / 1e6, lw, lc, n / (rw / 1e3),
        n / (rc / 1e3) }'
done
"$correct" "$work/model.json" "$work/small.csv" -o "$work/c_json.csv"
"$correct" "$work/model.mkgp" "$work/small.csv" -o "$work/c_mkgp.csv"
if ! cmp -s "$work/c_json.csv" "$work/c_mkgp.csv"; then
  echo "bench-model-load: the JSON and binary models corrected differently" >&2
  exit 1
fi
echo "bench-model-load: identical output from both models ($frames frames)"
