#!/usr/bin/env bash
# How far a run carried by its compact checkpoint (src/io/compact_checkpoint.hpp, studies/paper-bed-validation/README.md)
# strays from the same run resumed from its full checkpoint: both resume copies of a real run's state
# for the same number of gas steps, and their final.h5 are compared particle by particle
# (bench/state_distance.py). Also the two files' sizes and the time to write the compact one.
# Stop the run first (or pause it: kill -STOP, then kill -CONT). Prints key=value lines.
# Usage: bench/compact-resume.sh BINARY RUN_DIR [STEPS=20] [THREADS=2]
set -euo pipefail
[ $# -ge 2 ] || { echo "usage: bench/compact-resume.sh BINARY RUN_DIR [STEPS] [THREADS]" >&2; exit 2; }
binary="$1" run="$2" steps="${3:-20}" threads="${4:-2}"
[ -x "$binary" ] || { echo "compact-resume: no executable $binary" >&2; exit 2; }
[ -f "$run/checkpoint.h5" ] || { echo "compact-resume: no $run/checkpoint.h5" >&2; exit 2; }
here="$(cd "$(dirname "$0")" && pwd)"
work="$(mktemp -d /tmp/compact-resume.XXXXXX)"
trap 'rm -rf "$work"' EXIT
# The full copy: the checkpoint, the logs and links to the gas frames it knows (the on-the-fly
# eruption analysis replays them). The compact copy: its checkpoint alone, as on a new machine.
mkdir "$work/full" "$work/compact"
cp "$run/checkpoint.h5" "$run"/*.csv "$work/full/"
n_frames="$(/usr/bin/python3 -c "
import sys
sys.path.insert(0, sys.argv[1])
from freeboard_analysis.freeboard_h5 import read_checkpoint_counters
print(read_checkpoint_counters(sys.argv[2]).get('gas_frames', 0))" "$here/../analysis" "$run/checkpoint.h5")"
run_path="$(cd "$run" && pwd)"
for ((k = 0; k < n_frames; ++k)); do ln -s "$(printf '%s/gas_%06d.h5' "$run_path" "$k")" "$work/full/"; done
start=$(date +%s.%N)
"$binary" checkpoint compact "$run" "$work/compact/checkpoint.h5"
echo "compact_write_s=$(awk -v a="$start" -v b="$(date +%s.%N)" 'BEGIN {printf "%.2f", b - a}')"
for side in full compact; do
  output="$(OMP_WAIT_POLICY=passive "$binary" run --resume "$work/$side" --threads "$threads" --max-steps "$steps" --quiet 2> "$work/$side.err")"
  echo "$side: wall_s=$(echo "$output" | sed -n 's/^wall_s=//p') simulated_time_s=$(echo "$output" | sed -n 's/^simulated_time_s=//p')"
done
/usr/bin/python3 "$here/state_distance.py" "$work/full/final.h5" "$work/compact/final.h5"
