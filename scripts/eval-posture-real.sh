#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Posture correction on real Kinect recordings, which have no ground truth: every UTKinect-Action3D
# and MSR Action3D skeleton file in ../shared/data/kinect, converted by skeleton-convert, then
# corrected by a local GP mixture trained on simulated pairs only (posture-sim: the procedural
# walk, wave and turn and every real mocap clip in ../shared/data/mocap, each with the default
# error model, seed 1, and a randomised one, seed 11) and filtered by the model-free baselines
# (the Kinect SDK's Holt smoothing, the one-euro filter) and the per-joint mean offset.
# Prints, per recording and method, posture-eval --no-truth's figures: the mean coefficient of
# variation of the bone lengths (%), the left/right asymmetry of bone lengths (%), the jitter
# (mean |second difference|, mm) and the mean displacement from the raw input (cm); then the
# means over all recordings and the issue's goals against raw (bone variation and asymmetry at
# least 50 % below raw, jitter not above raw nor Holt's, displacement at most 6 cm).
# Usage: [LGP_OPTIONS="..."] scripts/eval-posture-real.sh (LGP_OPTIONS: extra posture-correct
# options for the LGP rows, for ablations; uses $MORPHKIT_BUILD_DIR, default build/; exits 0 with a
# message when ../shared/data is absent)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${MORPHKIT_BUILD_DIR:-$root/build}"
bin="$build/bin"
for t in posture-sim posture-train posture-correct posture-eval skeleton-convert; do
  [[ -x "$bin/$t" ]] || { echo "eval-posture-real: $bin/$t not built (run scripts/setup.sh)"; exit 1; }
done
data="$root/../shared/data"
if [[ ! -d "$data/kinect" || ! -d "$data/mocap" ]]; then
  echo "eval-posture-real: $data/kinect or $data/mocap absent, skipped"
  exit 0
fi
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
cd "$tmp"

: >train.txt
n=0
add_pair() {  # posture-sim options...
  n=$((n + 1))
  "$bin/posture-sim" "$@" --seed 1 -k "t$n.k.csv" -m "t$n.m.csv"
  "$bin/posture-sim" "$@" --seed 11 --random-errors -k "t${n}r.k.csv" -m "t${n}r.m.csv"
  printf 't%s.k.csv t%s.m.csv\nt%sr.k.csv t%sr.m.csv\n' "$n" "$n" "$n" "$n" >>train.txt
}
for m in walk wave turn; do add_pair --motion "$m" --seconds 10; done
while IFS= read -r clip; do add_pair --clip "$clip"; done < <(
  find "$data/mocap" \( -name '*.bvh' -o -name '*.amc' -o -name '*.v3d' \) | sort)
"$bin/posture-train" --list train.txt -o model.json

methods=(raw holt one-euro mean-offset LGP)
printf '%-34s %-12s %9s %9s %9s %9s\n' recording method "bone var" asymmetry jitter displ.
: >rows.txt
recordings=()
for f in "$data"/kinect/utkinect/joints_*.txt; do recordings+=("utkinect:$f"); done
for f in "$data"/kinect/msr_action3d/*_skeleton3D.txt; do recordings+=("msr-action3d:$f"); done
for r in "${recordings[@]}"; do
  format="${r%%:*}" file="${r#*:}" name="$(basename "${file%.txt}")"
  "$bin/skeleton-convert" "$file" --from "$format" -o raw.csv
  "$bin/posture-correct" --method holt raw.csv -o holt.csv
  "$bin/posture-correct" --method one-euro raw.csv -o one-euro.csv
  "$bin/posture-correct" model.json raw.csv --method mean-offset --w-temporal 0 --w-reliability 0 \
    -o mean-offset.csv
  # shellcheck disable=SC2086
  "$bin/posture-correct" model.json raw.csv ${LGP_OPTIONS:-} -o LGP.csv
  "$bin/posture-eval" --no-truth raw.csv holt.csv one-euro.csv mean-offset.csv LGP.csv |
    awk -v name="$name" 'NR >= 2 && NR <= 6 {
      split("raw holt one-euro mean-offset LGP", m, " ")
      printf "%-34s %-12s %9.3f %9.3f %9.3f %9.3f\n", name, m[NR - 1], $1, $2, $3, $4 }' |
    tee -a rows.txt
done
echo
# The means per dataset (UTKinect files are joints_*, MSR Action3D files *_skeleton3D).
awk '{ d = ($1 ~ /^joints_/) ? "UTKinect" : "MSR Action3D"; k = d " " $2
       a[k] += $3; b[k] += $4; c[k] += $5; e[k] += $6; ++n[k] } END {
  split("raw holt one-euro mean-offset LGP", m, " ")
  split("UTKinect|MSR Action3D", ds, "|")
  for (x = 1; x <= 2; ++x) for (i = 1; i <= 5; ++i) { k = ds[x] " " m[i]; if (!n[k]) continue
    printf "%-34s %-12s %9.3f %9.3f %9.3f %9.3f\n", "mean, " ds[x] " (" n[k] ")", m[i],
      a[k]/n[k], b[k]/n[k], c[k]/n[k], e[k]/n[k] } }' rows.txt
echo
awk '{ s1[$2] += $3; s2[$2] += $4; s3[$2] += $5; s4[$2] += $6; ++c[$2] } END {
  split("raw holt one-euro mean-offset LGP", m, " ")
  printf "%-34s %-12s %9s %9s %9s %9s\n", "mean over recordings", "", "bone var", "asymmetry", "jitter", "displ."
  for (i = 1; i <= 5; ++i) { k = m[i]
    printf "%-34s %-12s %9.3f %9.3f %9.3f %9.3f\n", "", k, s1[k]/c[k], s2[k]/c[k], s3[k]/c[k], s4[k]/c[k] }
  r = "raw"; g = "LGP"; h = "holt"
  printf "\nLGP against raw: bone variation %+.1f%%, asymmetry %+.1f%%, jitter %+.1f%% (Holt %+.1f%%); displacement %.2f cm\n",
    100 * (s1[g] / s1[r] - 1), 100 * (s2[g] / s2[r] - 1), 100 * (s3[g] / s3[r] - 1),
    100 * (s3[h] / s3[r] - 1), s4[g] / c[g]
  printf "goals: bone variation -50%%: %s, asymmetry -50%%: %s, jitter <= raw and <= Holt: %s, displacement <= 6 cm: %s\n",
    (s1[g] <= 0.5 * s1[r]) ? "met" : "NOT met", (s2[g] <= 0.5 * s2[r]) ? "met" : "NOT met",
    (s3[g] <= s3[r] && s3[g] <= s3[h]) ? "met" : "NOT met", (s4[g] / c[g] <= 6) ? "met" : "NOT met" }' rows.txt
