#!/usr/bin/env bash
# A/B of two freeboard binaries on a real run's state: both resume copies of the run's checkpoint for
# the same number of gas steps, alternating for ROUNDS rounds, and the first round's final.h5 of each
# is compared bit for bit (bench/compare_runs.py), so that a change meant to alter only the speed is
# shown to leave the numbers alone. Prints key=value lines: per round and binary its particle-steps per
# second over the run's invocation (start-up included), its wall time and the mean DEM, coupling and gas time
# per gas step of the steps of that invocation (flow_steps.csv); then the medians of the DEM time per step,
# their ratio (A over B: the speed-up of B) and whether the results are identical.
# Pause other work on the machine first (a background run: kill -STOP, then kill -CONT).
# Usage: bench/binary-ab.sh BINARY_A BINARY_B RUN_DIR [STEPS=40] [THREADS=2] [ROUNDS=2] [CASE]
# CASE, when given, is passed to the resumes (a finished run taken further: the same case with a later
# run.end_time).
set -euo pipefail
[ $# -ge 3 ] || { echo "usage: bench/binary-ab.sh BINARY_A BINARY_B RUN_DIR [STEPS] [THREADS] [ROUNDS]" >&2; exit 2; }
binary_a="$1" binary_b="$2" run="$3" steps="${4:-40}" threads="${5:-2}" rounds="${6:-2}" case_file="${7:-}"
case_argument=()
[ -z "$case_file" ] || case_argument=("$(cd "$(dirname "$case_file")" && pwd)/$(basename "$case_file")")
for binary in "$binary_a" "$binary_b"; do
  [ -x "$binary" ] || { echo "binary-ab: no executable $binary" >&2; exit 2; }
done
[ -f "$run/checkpoint.h5" ] || { echo "binary-ab: no $run/checkpoint.h5" >&2; exit 2; }
here="$(cd "$(dirname "$0")" && pwd)"
work="$(mktemp -d /tmp/binary-ab.XXXXXX)"
trap 'rm -rf "$work"' EXIT
# The resume needs the checkpoint and the run's logs (it appends to them), and the on-the-fly eruption
# analysis replays every gas frame, which are only read: links to them. The snapshots stay behind.
mkdir "$work/start"
cp "$run/checkpoint.h5" "$run"/*.csv "$work/start/"
for extra in eruptions.h5 averages.h5; do if [ -f "$run/$extra" ]; then cp "$run/$extra" "$work/start/"; fi; done
# Only the frames the checkpoint knows: a later frame of a run still going would be written again by
# the resumed copies (atomically, so over the link, but the link is better not there at all).
n_frames="$(/usr/bin/python3 -c "
import sys
sys.path.insert(0, sys.argv[1])
from freeboard_analysis.freeboard_h5 import read_checkpoint_counters
print(read_checkpoint_counters(sys.argv[2]).get('gas_frames', 0))" "$here/../analysis" "$run/checkpoint.h5")"
run_path="$(cd "$run" && pwd)"
for ((k = 0; k < n_frames; ++k)); do ln -s "$(printf '%s/gas_%06d.h5' "$run_path" "$k")" "$work/start/"; done

rate_a=() rate_b=() step_a=() step_b=()
for round in $(seq 1 "$rounds"); do
  for side in a b; do
    binary="$binary_a"; [ "$side" = b ] && binary="$binary_b"
    directory="$work/$side-$round"
    cp -a "$work/start" "$directory"
    output="$(OMP_WAIT_POLICY=passive "$binary" run "${case_argument[@]}" --resume "$directory" --threads "$threads" --max-steps "$steps" --quiet)"
    rate="$(echo "$output" | sed -n 's/^particle_steps_per_second=//p')"
    wall="$(echo "$output" | sed -n 's/^wall_s=//p')"
    # Columns dem_s, coupling_s, gas_s and tracer_s of the invocation's own rows, and the gas step.
    read -r dem coupling gas tracer step gas_step < <(tail -n "$steps" "$directory/flow_steps.csv" | awk -F, '
      {d += $9; c += $10; g += $11; t += $19; if (NR > 1) h = $2 - last; last = $2}
      END {printf "%.4f %.4f %.4f %.4f %.4f %.6g\n", d / NR, c / NR, g / NR, t / NR, (d + c + g + t) / NR, h}')
    echo "round=$round binary=$side particle_steps_per_second=$rate wall_s=$wall dem_s_per_step=$dem coupling_s_per_step=$coupling gas_s_per_step=$gas tracer_s_per_step=$tracer step_s=$step"
    if [ "$side" = a ]; then rate_a+=("$dem") step_a+=("$step"); else rate_b+=("$dem") step_b+=("$step"); fi
  done
done
median() { printf '%s\n' "$@" | sort -g | awk '{v[NR]=$1} END {print (NR % 2) ? v[(NR+1)/2] : (v[NR/2]+v[NR/2+1])/2}'; }
median_a="$(median "${rate_a[@]}")" median_b="$(median "${rate_b[@]}")"
echo "median_dem_s_per_step_a=$median_a"
echo "median_dem_s_per_step_b=$median_b"
echo "speedup_b_over_a=$(awk -v a="$median_a" -v b="$median_b" 'BEGIN {printf "%.3f", a / b}')"
# The whole step (DEM, coupling, gas, tracers; output excluded) and what it costs per simulated second.
for side in a b; do
  if [ "$side" = a ]; then median_step="$(median "${step_a[@]}")"; else median_step="$(median "${step_b[@]}")"; fi
  echo "median_step_s_$side=$median_step"
  echo "minutes_per_simulated_second_$side=$(awk -v s="$median_step" -v h="$gas_step" 'BEGIN {printf "%.1f", s / h / 60}')"
done
if /usr/bin/python3 "$here/compare_runs.py" "$work/a-1/final.h5" "$work/b-1/final.h5" > "$work/compare.txt"; then
  echo "identical=1"
else
  echo "identical=0"; cat "$work/compare.txt"
fi
