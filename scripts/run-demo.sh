#!/usr/bin/env bash
# make demo: run the default case and draw its final state.
set -euo pipefail
build_dir="${1:-build}"
case_file="cases/settle-slab/case.toml"
out_dir="output/settle-slab"
"$build_dir/freeboard" check "$case_file"
"$build_dir/freeboard" run "$case_file" --out "$out_dir"
/usr/bin/python3 analysis/plot_particles.py "$out_dir/final.h5" "$out_dir/final_particles.png"
echo "demo: outputs in $out_dir (open particles.xmf in ParaView; final_particles.png)"
