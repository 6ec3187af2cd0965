#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Posture correction on data the model has not seen: other motions, bodies, sensors and sources.
# Two protocols, fixed before any tuning (docs/man/posture-correct.md, "Evaluation"):
#
#   tune    procedural motions only (posture-sim --motion): trained on walk, wave and turn
#           (SECONDS each, seed 1 with the default error model and seed 11 with a randomised
#           one); tested on reach, hide, cross and calibrate (motions missing from training) and
#           on walk and wave by subjects 1.50 m and 1.95 m tall (trained at 1.75 m), each with a
#           randomised error model of its own (--random-errors, seeds 31...). Options of
#           posture-correct were chosen on this protocol only.
#   report  leave-one-source-out over every real mocap clip in ../shared/data/mocap
#           (Bandai-Namco, CMU, HDM05, UMONS), each through posture-sim: for each source, the
#           model is trained on every clip of the other sources (each clip twice: the default
#           error model with seed 1, and a randomised one with seed 100 + clip number) and tested
#           on every clip of the held-out source with a randomised error model that training
#           did not use (seed 200 + clip number). Never used for tuning; the README quotes it.
#
# Prints the eq. 5.23 error (cm) per test clip for: raw Kinect; the Kinect SDK's Holt smoothing
# (default preset) and the one-euro filter (no model); the per-joint mean offset of the model's
# training samples; the local GP mixture (S+T+R, the defaults); then the mean over all clips.
# Two diagnostic columns follow (not part of the comparison): the raw and LGP errors without
# the clip's mean offset (posture-eval's "error without it"), the part of the error that a
# constant translation, such as the drawn sensor's depth bias, does not explain.
# Usage: [LGP_OPTIONS="..."] scripts/eval-posture-generalise.sh tune|report [SECONDS]
# (LGP_OPTIONS: extra posture-correct options for the LGP column, for ablations)
# (SECONDS of procedural motion, default 10; uses $MORPHKIT_BUILD_DIR, default build/; `report`
# needs ../shared/data and exits 0 with a message when it is absent.)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${MORPHKIT_BUILD_DIR:-$root/build}"
bin="$build/bin"
protocol="${1:-}"
seconds="${2:-10}"
[[ "$protocol" == tune || "$protocol" == report ]] || {
  echo "usage: $0 tune|report [SECONDS]" >&2
  exit 2
}
for t in posture-sim posture-train posture-correct posture-eval; do
  [[ -x "$bin/$t" ]] || { echo "eval-posture-generalise: $bin/$t not built (run scripts/setup.sh)"; exit 1; }
done
data="$root/../shared/data/mocap"
if [[ "$protocol" == report && ! -d "$data" ]]; then
  echo "eval-posture-generalise: $data absent, report protocol skipped"
  exit 0
fi
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
cd "$tmp"

# evaluate NAME MODEL: one line of errors (cm) for test clip NAME (test_NAME.k.csv, .m.csv).
evaluate() {
  local name="$1" model="$2" k="test_$1.k.csv" m="test_$1.m.csv"
  local e=() centred=()
  e+=("$("$bin/posture-eval" "$k" "$m" | awk 'NR == 2 { print $1 }')")
  centred+=("$("$bin/posture-eval" "$k" "$m" | awk '/^\[1\]/ { print $5 }')")
  for method in holt one-euro; do
    "$bin/posture-correct" --method "$method" "$k" -o c.csv
    e+=("$("$bin/posture-eval" c.csv "$m" | awk 'NR == 2 { print $1 }')")
  done
  "$bin/posture-correct" "$model" "$k" --method mean-offset --w-temporal 0 --w-reliability 0 -o c.csv
  e+=("$("$bin/posture-eval" c.csv "$m" | awk 'NR == 2 { print $1 }')")
  # shellcheck disable=SC2086
  "$bin/posture-correct" "$model" "$k" ${LGP_OPTIONS:-} -o c.csv
  e+=("$("$bin/posture-eval" c.csv "$m" | awk 'NR == 2 { print $1 }')")
  centred+=("$("$bin/posture-eval" c.csv "$m" | awk '/^\[1\]/ { print $5 }')")
  printf '%-44s %7s %7s %7s %7s %7s  %7s %7s\n' "$name" "${e[@]}" "${centred[@]}" |
    tee -a rows.txt
}

header() {
  printf '%-44s %7s %7s %7s %7s %7s  %7s %7s\n' "$1" raw holt 1euro offset LGP raw-c LGP-c
}

summary() {
  awk '{ for (i = 2; i <= 8; ++i) s[i] += $i; ++n
         worse += ($6 > $2); } END {
    printf "%-44s %7.2f %7.2f %7.2f %7.2f %7.2f  %7.2f %7.2f\n", "mean over " n " clips", s[2]/n, s[3]/n, s[4]/n, s[5]/n, s[6]/n, s[7]/n, s[8]/n
    best = s[3] < s[4] ? s[3] : s[4]
    printf "LGP against raw %+.1f%%, mean offset %+.1f%%, better filter %+.1f%%; clips worse than raw: %d\n",
      100 * (s[6] / s[2] - 1), 100 * (s[6] / s[5] - 1), 100 * (s[6] / best - 1), worse }' rows.txt
}

if [[ "$protocol" == tune ]]; then
  : >train.txt
  for m in walk wave turn; do
    "$bin/posture-sim" --motion "$m" --seconds "$seconds" --seed 1 -k "tr_$m.k.csv" -m "tr_$m.m.csv"
    "$bin/posture-sim" --motion "$m" --seconds "$seconds" --seed 11 --random-errors \
      -k "tr_${m}_r.k.csv" -m "tr_${m}_r.m.csv"
    echo "tr_$m.k.csv tr_$m.m.csv" >>train.txt
    echo "tr_${m}_r.k.csv tr_${m}_r.m.csv" >>train.txt
  done
  "$bin/posture-train" --list train.txt -o model.json
  seed=31
  tests=()
  for m in reach hide cross calibrate; do
    "$bin/posture-sim" --motion "$m" --seconds "$seconds" --seed "$seed" --random-errors \
      -k "test_$m.k.csv" -m "test_$m.m.csv"
    tests+=("$m")
    seed=$((seed + 1))
  done
  for h in 1.5 1.95; do
    for m in walk wave; do
      "$bin/posture-sim" --motion "$m" --height "$h" --seconds "$seconds" --seed "$seed" \
        --random-errors -k "test_${m}_$h.k.csv" -m "test_${m}_$h.m.csv"
      tests+=("${m}_$h")
      seed=$((seed + 1))
    done
  done
  echo "tune protocol: eq. 5.23 error (cm); trained on procedural walk, wave, turn"
  header "test clip"
  for t in "${tests[@]}"; do evaluate "$t" model.json; done
  summary
  exit 0
fi

# report: leave one source out.
sources=(bandai_namco cmu hdm05 umons)
declare -A clips
for s in "${sources[@]}"; do
  clips[$s]="$(find "$data/$s" -maxdepth 1 \( -name '*.bvh' -o -name '*.amc' -o -name '*.v3d' \) | sort)"
done
# simulate FILE SEED-OPTIONS... -> OUT.k.csv OUT.m.csv
simulate() {
  local file="$1" out="$2"
  shift 2
  "$bin/posture-sim" --clip "$file" "$@" -k "$out.k.csv" -m "$out.m.csv"
}
number=0
declare -A clip_number
for s in "${sources[@]}"; do
  for f in ${clips[$s]}; do
    number=$((number + 1))
    clip_number[$f]=$number
    simulate "$f" "train_$number" --seed 1
    simulate "$f" "train_${number}_r" --seed $((100 + number)) --random-errors
    simulate "$f" "test_$(basename "${f%.*}")" --seed $((200 + number)) --random-errors
  done
done
echo "report protocol (leave one source out): eq. 5.23 error (cm) per held-out clip"
for held in "${sources[@]}"; do
  : >train.txt
  for s in "${sources[@]}"; do
    [[ "$s" == "$held" ]] && continue
    for f in ${clips[$s]}; do
      n=${clip_number[$f]}
      echo "train_$n.k.csv train_$n.m.csv" >>train.txt
      echo "train_${n}_r.k.csv train_${n}_r.m.csv" >>train.txt
    done
  done
  "$bin/posture-train" --list train.txt -o "without_$held.json"
  header "held out: $held"
  for f in ${clips[$held]}; do evaluate "$(basename "${f%.*}")" "without_$held.json"; done
done
summary
