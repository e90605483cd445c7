#!/usr/bin/env bash
# thread-scaling.sh: the DEM engine and the coupled step of the reference bed at 1, 2, 4, 8 and 16
# OpenMP threads, on one settled bed, with alternating repeats.
#
# Runs `freeboard bench dem` and `freeboard bench coupled` on bench/beds/bed_N.h5 (settled and cached by
# the first run: a few minutes for 250,000 particles) at every thread count, the counts in turn within
# each repeat so that a drift of the machine spreads over all of them. Thread counts above the machine's
# cores are skipped (a line says so): an oversubscribed count measures the scheduler, not the code.
# Prints key=value lines: per repeat and thread count the two rates (particle-steps per second), then
# per thread count their medians and the speed-up over one thread, and the machine's facts
# (nproc, load average before, git hash). It does not build Freeboard: build/freeboard must exist.
#
# usage: bench/thread-scaling.sh [--particles N] [--dem-steps S] [--flow-steps F] [--repeats R] [--threads "1 2 4 8 16"]
set -euo pipefail

particles=250000
dem_steps=500
flow_steps=10
repeats=3
thread_counts="1 2 4 8 16"
while [ $# -gt 0 ]; do
  case "$1" in
    --particles) particles="${2:?--particles needs a value}"; shift 2 ;;
    --dem-steps) dem_steps="${2:?--dem-steps needs a value}"; shift 2 ;;
    --flow-steps) flow_steps="${2:?--flow-steps needs a value}"; shift 2 ;;
    --repeats) repeats="${2:?--repeats needs a value}"; shift 2 ;;
    --threads) thread_counts="${2:?--threads needs a list}"; shift 2 ;;
    -h|--help) sed -n '2,13p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "thread-scaling: unknown argument '$1' (expected --particles, --dem-steps, --flow-steps, --repeats, --threads)" >&2; exit 2 ;;
  esac
done
for value in "$particles" "$dem_steps" "$flow_steps" "$repeats" $thread_counts; do
  [[ "$value" =~ ^[1-9][0-9]*$ ]] || { echo "thread-scaling: '$value' must be a positive integer" >&2; exit 2; }
done

bench_dir="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
freeboard="$(dirname "$bench_dir")/build/freeboard"
[ -x "$freeboard" ] || { echo "thread-scaling: no $freeboard (make build first)" >&2; exit 2; }
bed="$bench_dir/beds/bed_$particles.h5"
mkdir -p "$bench_dir/beds"
cores=$(nproc)
echo "benchmark=thread-scaling"
echo "git_hash=$(git -C "$bench_dir" rev-parse --short HEAD 2>/dev/null || echo unknown)"
echo "nproc=$cores"
echo "load_average_before=$(cut -d' ' -f1-3 /proc/loadavg)"
echo "particles=$particles"
export OMP_WAIT_POLICY=passive OMP_PROC_BIND=close OMP_PLACES=cores
# The bed, settled once (untimed).
[ -f "$bed" ] || "$freeboard" bench dem --particles "$particles" --steps 1 --threads "$cores" --bed "$bed" --quiet > /dev/null

counts=()
for threads in $thread_counts; do
  if [ "$threads" -gt "$cores" ]; then echo "threads=$threads skipped=more_than_the_${cores}_cores"; else counts+=("$threads"); fi
done
declare -A dem_rates coupled_rates
value_of() { sed -n "s/^$1=//p"; }
for repeat in $(seq 1 "$repeats"); do
  for threads in "${counts[@]}"; do
    dem=$("$freeboard" bench dem --particles "$particles" --steps "$dem_steps" --threads "$threads" --bed "$bed" --quiet |
      value_of particle_steps_per_second)
    coupled=$("$freeboard" bench coupled --bed "$bed" --steps "$flow_steps" --threads "$threads" --quiet |
      value_of coupled_particle_steps_per_second)
    echo "repeat=$repeat threads=$threads dem_particle_steps_per_second=$dem coupled_particle_steps_per_second=$coupled"
    dem_rates[$threads]+="$dem "
    coupled_rates[$threads]+="$coupled "
  done
done
median() { tr ' ' '\n' | grep -v '^$' | sort -g | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }
dem_one=$(echo "${dem_rates[${counts[0]}]}" | median)
coupled_one=$(echo "${coupled_rates[${counts[0]}]}" | median)
for threads in "${counts[@]}"; do
  dem=$(echo "${dem_rates[$threads]}" | median)
  coupled=$(echo "${coupled_rates[$threads]}" | median)
  awk -v t="$threads" -v d="$dem" -v c="$coupled" -v d1="$dem_one" -v c1="$coupled_one" -v t1="${counts[0]}" 'BEGIN {
    printf "threads=%d dem_median=%.4g coupled_median=%.4g dem_speedup_over_%d=%.3f coupled_speedup_over_%d=%.3f\n", t, d, c, t1, d / d1, t1, c / c1 }'
done
