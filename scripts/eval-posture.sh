#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# The posture evaluation of thesis 5.3 on simulated pairs (posture-sim): trains on walk, wave and
# turn (seed 1, SECONDS each), corrects held-out clips of the same motions with other seeds
# (2 and 3: other step lengths, phases and noise), and prints the eq. 5.23 error in cm per
# motion for: raw Kinect; the Kinect SDK's Holt smoothing (default preset) and the one-euro filter,
# which need no model; the two trivial baselines, (a) the per-joint mean training offset and
# (b) k-nearest neighbours (k = 5), both on every training sample (taken from the full-GP model,
# which keeps them all); the local GP mixture with the terms of Table 5.5 (S, S+T, S+R, S+T+R),
# with the eq. 5.10 weights, incremental, with eq. 5.20's undamped constant velocity and with a
# five times stronger reliability term; the full GP. Then each motion missing from the database
# in turn (trained on the other two): the same terms, offline and incrementally.
# Usage: [EVAL_SEEDS="4 5"] [PLOTS=DIR] scripts/eval-posture.sh [SECONDS]
# (held-out seeds, default 2 3; SECONDS default 10; uses $MORPHKIT_BUILD_DIR, default build/, as
# is; the full GP is trained with --max-iterations 20 to keep it to a few minutes; about 10
# minutes in all on 2 cores). PLOTS=DIR also writes DIR/posture-error.png, the per-frame
# error of raw Kinect, kNN and the local GP mixture (S+T+R) on the held-out turn of the first
# seed (thesis Fig. 5.9), and DIR/posture-trajectory.png, their HandLeft against the truth.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${MORPHKIT_BUILD_DIR:-$root/build}"
bin="$build/bin"
seconds="${1:-10}"
for t in posture-sim posture-train posture-correct posture-eval; do
  [[ -x "$bin/$t" ]] || { echo "eval-posture: $bin/$t not built (run scripts/setup.sh)"; exit 1; }
done
plots=""
if [[ -n "${PLOTS:-}" ]]; then plots="$(cd "$PLOTS" && pwd)"; fi
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
cd "$tmp"

motions=(walk wave turn)
read -r -a seeds <<<"${EVAL_SEEDS:-2 3}"
for m in "${motions[@]}"; do
  "$bin/posture-sim" --motion "$m" --seconds "$seconds" --seed 1 -k "train_$m.k.csv" -m "train_$m.m.csv"
  for s in "${seeds[@]}"; do
    "$bin/posture-sim" --motion "$m" --seconds "$seconds" --seed "$s" -k "test_${m}_$s.k.csv" \
      -m "test_${m}_$s.m.csv"
  done
done
for m in "${motions[@]}"; do echo "train_$m.k.csv train_$m.m.csv"; done > all.txt
"$bin/posture-train" --list all.txt -o lgp.json --report lgp_train.json
"$bin/posture-train" --list all.txt --full --max-iterations 20 -o full.json --report full_train.json
for m in "${motions[@]}"; do
  grep -v "train_$m\." all.txt > "without_$m.txt"
  "$bin/posture-train" --list "without_$m.txt" -o "without_$m.json"
done

S=(--w-temporal 0 --w-reliability 0)
# row NAME MODEL MOTIONS -- posture-correct options: the mean eq. 5.23 error (cm) per motion;
# an @ in MODEL stands for the motion (without_@.json: the model trained without it); MODEL none
# runs posture-correct without a model (the filters).
row() {
  local name="$1" model="$2" list="$3"
  shift 3
  local errors=""
  for m in $list; do
    for s in "${seeds[@]}"; do
      local input="test_${m}_$s.k.csv"
      if [[ "$model" == none ]]; then  # a filter without a model (--method holt, one-euro)
        "$bin/posture-correct" "$input" "$@" -o corrected.csv
        input=corrected.csv
      elif [[ "$model" != raw ]]; then
        "$bin/posture-correct" "${model//@/$m}" "$input" "$@" -o corrected.csv
        input=corrected.csv
      fi
      errors+=" $("$bin/posture-eval" "$input" "test_${m}_$s.m.csv" | awk 'NR == 2 { print $1 }')"
    done
  done
  # The mean over the seeds per motion, then over the motions (the clips have equal lengths).
  echo "$errors" | awk -v name="$name" -v k="${#seeds[@]}" '{
    line = sprintf("%-34s", name); total = 0; n = 0
    for (i = 1; i <= NF; i += k) {
      sum = 0; for (j = 0; j < k; ++j) sum += $(i + j)
      line = line sprintf(" %7.2f", sum / k); total += sum / k; ++n
    }
    print line sprintf(" %7.2f", total / n) }'
}

echo "eq. 5.23 error (cm), held-out seeds ${seeds[*]}, ${seconds} s per clip; training ${seconds} s per motion"
printf '%-34s %7s %7s %7s %7s\n' method walk wave turn mean
row "Kinect (raw)" raw "${motions[*]}"
row "Kinect SDK Holt smoothing" none "${motions[*]}" --method holt
row "one-euro filter" none "${motions[*]}" --method one-euro
row "(a) mean offset" full.json "${motions[*]}" --method mean-offset "${S[@]}"
row "(b) kNN, k = 5" full.json "${motions[*]}" --method knn "${S[@]}"
row "LGP  S" lgp.json "${motions[*]}" "${S[@]}"
row "LGP  S+T" lgp.json "${motions[*]}" --w-reliability 0
row "LGP  S+R" lgp.json "${motions[*]}" --w-temporal 0
row "LGP  S+T+R" lgp.json "${motions[*]}"
row "LGP  S+T+R incremental" lgp.json "${motions[*]}" --incremental
row "LGP  S+T+R, undamped eq. 5.20" lgp.json "${motions[*]}" --temporal-damping 1
row "LGP  S+T+R, w_R = 1" lgp.json "${motions[*]}" --w-reliability 1
row "LGP  S, eq. 5.10 weights" lgp.json "${motions[*]}" --thesis-weights "${S[@]}"
row "full GP  S" full.json "${motions[*]}" "${S[@]}"
row "full GP  S+T+R" full.json "${motions[*]}"
echo
echo "motion missing from the database (trained on the other two motions)"
printf '%-34s %7s %7s %7s %7s\n' method walk wave turn mean
row "Kinect (raw)" raw "${motions[*]}"
row "LGP  S" without_@.json "${motions[*]}" "${S[@]}"
row "LGP  S+T" without_@.json "${motions[*]}" --w-reliability 0
row "LGP  S+R" without_@.json "${motions[*]}" --w-temporal 0
row "LGP  S+T+R offline" without_@.json "${motions[*]}"
row "LGP  S+T+R incremental" without_@.json "${motions[*]}" --incremental
row "LGP  S+T+R, undamped eq. 5.20" without_@.json "${motions[*]}" --temporal-damping 1
if [[ -n "$plots" ]]; then
  cp "test_turn_${seeds[0]}.k.csv" kinect.csv
  "$bin/posture-correct" full.json kinect.csv --method knn "${S[@]}" -o kNN.csv
  "$bin/posture-correct" lgp.json kinect.csv -o local-GP.csv
  "$bin/posture-eval" kinect.csv kNN.csv local-GP.csv "test_turn_${seeds[0]}.m.csv" \
    --plot "$plots/posture-error.png" --trajectory HandLeft "$plots/posture-trajectory.png" >/dev/null
  echo "wrote $plots/posture-error.png and $plots/posture-trajectory.png"
fi
echo
python3 - lgp_train.json full_train.json <<'PY'
import json, sys
lgp, full = (json.load(open(f)) for f in sys.argv[1:])
print(f"training on {lgp['frames']} frames: LGP (Q=30, S=50) {lgp['seconds']:.1f} s, "
      f"full GP (20 L-BFGS-B iterations) {full['seconds']:.1f} s")
PY
