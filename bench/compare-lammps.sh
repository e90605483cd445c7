#!/usr/bin/env bash
# compare-lammps.sh: Freeboard's DEM engine against LAMMPS on the same settled bed, same machine, same cores.
#
# Runs `freeboard bench dem` on bench/beds/bed_N.h5 (settled and cached by the first run), converts that
# bed with bench/lammps_bed.py into a LAMMPS data file and an input with the same contact law, walls,
# time step and skin, runs LAMMPS (Debian's package, installed when missing) and prints key=value lines:
# particles, steps, threads, freeboard_particle_steps_per_second, lammps_particle_steps_per_second,
# ratio (Freeboard / LAMMPS), lammps_version, lammps_parallel, lammps_atoms, freeboard_contacts_per_particle,
# lammps_contacts_per_particle, git_hash, load_average_before (see bench/README.md). With --repeats R the
# two codes run alternately R times and the rates are the medians (the runs are listed too). It does not build
# Freeboard: build/freeboard must exist.
# Debian's LAMMPS has no OPENMP package, so T threads of Freeboard meet T MPI ranks of LAMMPS.
# Work files (data file, input, logs, the printed record) go to bench/lammps-work/.
#
# usage: bench/compare-lammps.sh [--particles N] [--steps S] [--threads T] [--repeats R]
set -euo pipefail

particles=20000
steps=1000
threads=1
repeats=1
while [ $# -gt 0 ]; do
  case "$1" in
    --particles) particles="${2:?--particles needs a value}"; shift 2 ;;
    --steps) steps="${2:?--steps needs a value}"; shift 2 ;;
    --threads) threads="${2:?--threads needs a value}"; shift 2 ;;
    --repeats) repeats="${2:?--repeats needs a value}"; shift 2 ;;
    -h|--help) sed -n '2,14p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "compare-lammps: unknown argument '$1' (expected --particles, --steps, --threads, --repeats)" >&2; exit 2 ;;
  esac
done
for pair in "particles=$particles" "steps=$steps" "threads=$threads" "repeats=$repeats"; do
  [[ "${pair#*=}" =~ ^[1-9][0-9]*$ ]] || { echo "compare-lammps: --${pair%%=*} '${pair#*=}' must be a positive integer" >&2; exit 2; }
done

bench_dir="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(dirname "$bench_dir")"
freeboard="$root/build/freeboard"
beds="$bench_dir/beds"
work="$bench_dir/lammps-work"
mkdir -p "$beds" "$work"
bed="$beds/bed_${particles}.h5"
tag="n${particles}_s${steps}_t${threads}"
# Other jobs on the cores skew both timings: the load before the runs goes into the record.
load_before="$(cut -d ' ' -f 1 /proc/loadavg)"

# 1. LAMMPS from Debian. The package index is refreshed only when the install fails, because a stale
#    index is the usual reason and a refresh costs a minute.
if ! dpkg-query -W -f='${Status}' lammps 2>/dev/null | grep -q "install ok installed"; then
  echo "compare-lammps: installing Debian's lammps" >&2
  as_root=()
  [ "$(id -u)" -ne 0 ] && as_root=(sudo)
  export DEBIAN_FRONTEND=noninteractive
  if ! "${as_root[@]}" apt-get install -y -qq lammps >/dev/null; then
    "${as_root[@]}" apt-get update -qq >/dev/null
    "${as_root[@]}" apt-get install -y -qq lammps >/dev/null
  fi
fi
lmp="$(command -v lmp || true)"
[ -n "$lmp" ] || { echo "compare-lammps: the lammps package is installed but ships no 'lmp' on PATH" >&2; exit 1; }

# 2. Freeboard. Another build may be relinking the binary: wait for it rather than fail.
for _ in $(seq 60); do [ -x "$freeboard" ] && break; sleep 10; done
[ -x "$freeboard" ] || { echo "compare-lammps: $freeboard missing after 10 minutes; build it first (make build)" >&2; exit 1; }
[ -f "$bed" ] || echo "compare-lammps: no $bed yet; Freeboard settles the bed first (minutes)" >&2
value() {  # value KEY FILE: the value of a key=value line, empty when absent
  sed -n "s/^$1=//p" "$2" | head -n 1
}
median() {  # median of the numbers given as arguments
  printf '%s\n' "$@" | sort -g | awk '{v[NR] = $1} END {print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2}'
}
freeboard_out="$work/freeboard_$tag.txt"
data="$work/bed_${particles}.data"
input="$work/in_$tag.lmp"
log="$work/log_$tag.lammps"
freeboard_rates=()
lammps_rates=()
# Freeboard and LAMMPS alternate, so that drift of the (virtual) machine's speed hits both alike; the
# ratio is that of the medians.
for repeat in $(seq "$repeats"); do
  "$freeboard" bench dem --particles "$particles" --steps "$steps" --threads "$threads" --bed "$bed" \
    > "$freeboard_out"
  freeboard_rate="$(value particle_steps_per_second "$freeboard_out")"
  [ -n "$freeboard_rate" ] || { echo "compare-lammps: no particle_steps_per_second in $freeboard_out" >&2; exit 1; }
  [ -f "$bed" ] || { echo "compare-lammps: Freeboard did not write the bed $bed" >&2; exit 1; }
  freeboard_rates+=("$freeboard_rate")

  [ "$repeat" -gt 1 ] || /usr/bin/python3 "$bench_dir/lammps_bed.py" "$bed" "$data" "$input" "$steps" > "$work/convert_$tag.txt"
  (cd "$work" && OMP_NUM_THREADS=1 mpirun --allow-run-as-root -np "$threads" \
    "$lmp" -in "$input" -log "$log" -screen none -nocite)
  loop_line="$(grep '^Loop time of' "$log" | tail -n 1)"
  [ -n "$loop_line" ] || { echo "compare-lammps: no 'Loop time of' line in $log" >&2; exit 1; }
  read -r loop_seconds lammps_procs lammps_steps lammps_atoms < <(
    echo "$loop_line" | awk '{print $4, $6, $9, $12}')
  [ "$lammps_steps" = "$steps" ] || { echo "compare-lammps: LAMMPS ran $lammps_steps steps, not $steps" >&2; exit 1; }
  lammps_rates+=("$(awk -v n="$lammps_atoms" -v s="$lammps_steps" -v t="$loop_seconds" 'BEGIN {printf "%.5g", n * s / t}')")
done
freeboard_rate="$(median "${freeboard_rates[@]}")"
lammps_rate="$(median "${lammps_rates[@]}")"
lammps_contacts="$(awk -v last="$((steps + 1))" '$1 == last && NF == 4 {c = $4} END {print c}' "$log")"
lammps_version="$(sed -n 's/^LAMMPS (\(.*\))$/\1/p' "$log" | head -n 1)"
lammps_package="$(dpkg-query -W -f='${Version}' lammps)"

record="$work/compare_$tag.txt"
{
  echo "particles=$(value particles "$freeboard_out")"
  echo "steps=$steps"
  echo "threads=$threads"
  echo "freeboard_particle_steps_per_second=$freeboard_rate"
  echo "lammps_particle_steps_per_second=$lammps_rate"
  echo "repeats=$repeats"
  echo "freeboard_runs=${freeboard_rates[*]}"
  echo "lammps_runs=${lammps_rates[*]}"
  echo "ratio=$(awk -v f="$freeboard_rate" -v l="$lammps_rate" 'BEGIN {printf "%.4g", f / l}')"
  echo "lammps_version=$lammps_version (Debian $lammps_package)"
  echo "lammps_parallel=mpi ranks=$lammps_procs"
  echo "lammps_atoms=$lammps_atoms"
  echo "freeboard_contacts_per_particle=$(value contacts_per_particle "$freeboard_out")"
  echo "lammps_contacts_per_particle=$lammps_contacts"
  echo "git_hash=$(value git_hash "$freeboard_out")"
  echo "load_average_before=$load_before"
} > "$record"
cat "$record"
