#!/usr/bin/env bash
# The speed record of docs/performance.md ("Speed: the engine against its bounds"), in one sitting:
#  1. the memory bandwidth (STREAM kernels) on 1 and 2 threads;
#  2. Freeboard against LAMMPS on the settled 50,000 and 250,000 beds, 1 and 2 threads, three
#     alternating repeats each (bench/dem-study.sh --lammps-only);
#  3. with BASELINE (an older freeboard binary): bench dem of both binaries alternating, three repeats
#     per thread count on the 250,000 bed, and bench coupled of both, three repeats per thread count.
# Usage: bench/speed-study.sh [BASELINE]     (about 25 minutes on 2 cores; run it on a quiet machine)
set -euo pipefail
cd "$(dirname "$0")/.."
baseline="${1:-}"
current=build/freeboard
steps=400
echo "study=speed git_hash=$(git rev-parse --short=12 HEAD) machine_cores=$(nproc) load_average_before=$(cut -d' ' -f1 /proc/loadavg)"
for threads in 1 2; do
  "$current" bench memory --threads "$threads" --megabytes 512 --repeats 5 |
    grep -E '^(threads|copy_bytes_per_second|triad_bytes_per_second)=' | tr '\n' ' '
  echo
done
for particles in 50000 250000; do
  bash bench/dem-study.sh --particles "$particles" --steps "$steps" --lammps-only | grep -v '^study='
done
[ -n "$baseline" ] || exit 0
bed=bench/beds/bed_250000.h5
for repeat in 1 2 3; do
  for threads in 1 2; do
    for binary in "$baseline" "$current"; do
      side=current; [ "$binary" = "$baseline" ] && side=baseline
      "$binary" bench dem --particles 250000 --steps "$steps" --threads "$threads" --bed "$bed" --quiet |
        grep -E '^(threads|particle_steps_per_second|bytes_per_particle|data_bytes_per_particle)=' | tr '\n' ' '
      echo "binary=$side benchmark=dem repeat=$repeat"
    done
  done
done
for repeat in 1 2 3; do
  for threads in 1 2; do
    for binary in "$baseline" "$current"; do
      side=current; [ "$binary" = "$baseline" ] && side=baseline
      "$binary" bench coupled --bed "$bed" --steps 10 --threads "$threads" --quiet |
        grep -E '^(threads|dem_only_particle_steps_per_second|coupled_particle_steps_per_second|coupled_over_dem_only|share_dem|share_coupling|share_gas|ms_dem_per_flow_step|ms_coupling_per_flow_step|ms_gas_per_flow_step)=' |
        tr '\n' ' '
      echo "binary=$side benchmark=coupled repeat=$repeat"
    done
  done
done
