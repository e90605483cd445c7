#!/usr/bin/env bash
# The DEM performance study recorded in docs/performance.md: the 250,000-particle reference bed on 1 and 2
# threads (three alternating repeats each, to show the spread), then Freeboard against LAMMPS at both
# thread counts (three alternating repeats, ratio of the medians).
# Usage: bench/dem-study.sh [--particles N] [--steps S] [--lammps-only]    (defaults 250000 and 400)
# --lammps-only: the comparison with LAMMPS alone (bench/speed-study.sh runs it for each bed).
set -euo pipefail
cd "$(dirname "$0")/.."
particles=250000
steps=400
lammps_only=0
while [ $# -gt 0 ]; do
  case "$1" in
    --particles) particles="$2"; shift 2 ;;
    --steps) steps="$2"; shift 2 ;;
    --lammps-only) lammps_only=1; shift ;;
    *) echo "dem-study: unknown option $1" >&2; exit 2 ;;
  esac
done
mkdir -p bench/beds
bed="bench/beds/bed_${particles}.h5"
echo "study=dem particles=$particles steps=$steps machine_cores=$(nproc) cpu=\"$(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs)\""
# Thread counts alternate, so that drift of the virtual machine's speed hits both alike.
if [ "$lammps_only" = 0 ]; then
  for repeat in 1 2 3; do
    for threads in 1 2; do
      build/freeboard bench dem --particles "$particles" --steps "$steps" --threads "$threads" --bed "$bed" --quiet |
        grep -E '^(threads|particle_steps_per_second|contacts_per_particle|peak_rss_bytes|bytes_per_particle|data_bytes_per_particle|git_hash)=' |
        tr '\n' ' '
      echo "repeat=$repeat"
    done
  done
fi
for threads in 1 2; do
  bash bench/compare-lammps.sh --particles "$particles" --steps "$steps" --threads "$threads" --repeats 3 |
    grep -E '^(particles|threads|freeboard_particle_steps_per_second|lammps_particle_steps_per_second|ratio|freeboard_runs|lammps_runs|freeboard_contacts_per_particle|lammps_contacts_per_particle)=' |
    tr '\n' ' '
  echo
done
