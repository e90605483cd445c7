#!/usr/bin/env bash
# make demo: run the default case (cases/demo, a small bubbling bed with a central jet) and draw it.
set -euo pipefail
build_dir="${1:-build}"
case_file="cases/demo/case.toml"
out_dir="output/demo"
"$build_dir/freeboard" check "$case_file"
"$build_dir/freeboard" run "$case_file" --out "$out_dir"
for snapshot in "$out_dir"/particles_0000{11,14}.h5 "$out_dir/final.h5"; do
  stem="$(basename "$snapshot" .h5)"
  /usr/bin/python3 analysis/plot_particles.py "$snapshot" "$out_dir/${stem}_particles.png"
  /usr/bin/python3 analysis/plot_voidage.py "$snapshot" "$out_dir/${stem}_voidage.png"
done
echo "demo: outputs in $out_dir (open particles.xmf in ParaView; *_particles.png, *_voidage.png)"
