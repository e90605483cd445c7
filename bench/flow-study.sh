#!/usr/bin/env bash
# The gas-solver study recorded in docs/performance.md: `freeboard bench flow` on the paper's grid for
# each linear-solver choice and coupling, against `freeboard bench dem` on the 250,000-particle bed run
# in the same sitting, to express the flow step as a share of a coupled step (one flow step of 1e-4 s
# per 40 DEM steps of 2.5e-6 s).
# Usage: bench/flow-study.sh [--steps S] [--dem-steps S]    (defaults 200 and 200)
set -euo pipefail
cd "$(dirname "$0")/.."
steps=200
dem_steps=200
while [ $# -gt 0 ]; do
  case "$1" in
    --steps) steps="$2"; shift 2 ;;
    --dem-steps) dem_steps="$2"; shift 2 ;;
    *) echo "flow-study: unknown option $1" >&2; exit 2 ;;
  esac
done
keys='^(linear_solver|coupling|velocity_relaxation|pressure_relaxation|freeze_pressure_matrix|ms_per_step|outer_iterations_per_step|most_outer_iterations|ms_momentum_assembly|ms_momentum_solve|ms_pressure_assembly|ms_pressure_solve|largest_final_mass_residual|git_hash)='
echo "study=flow steps=$steps machine_cores=$(nproc) cpu=\"$(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs)\""
run_flow() {
  build/freeboard bench flow --steps "$steps" --quiet "$@" | grep -E "$keys" | tr '\n' ' '
  echo
}
# The defaults (SIMPLEC 0.9/1.0, pressure factor reused within the step, automatic solvers).
run_flow
run_flow --linear-solver direct
run_flow --linear-solver iterative
run_flow --freeze-pressure-matrix off
# MFiX's relaxation with SIMPLE, the baseline the defaults were chosen against.
run_flow --coupling simple --velocity-relaxation 0.5 --pressure-relaxation 0.8 --freeze-pressure-matrix off
bed=bench/beds/bed_250000.h5
for threads in 1 2; do
  build/freeboard bench dem --particles 250000 --steps "$dem_steps" --threads "$threads" --bed "$bed" --quiet |
    grep -E '^(threads|particle_steps_per_second|git_hash)=' | tr '\n' ' '
  echo
done
