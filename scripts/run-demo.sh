#!/usr/bin/env bash
# make demo: run the default case (cases/demo, a small bubbling bed with a central jet whose gas is
# tagged by a tracer) and draw it.
set -euo pipefail
build_dir="${1:-build}"
case_file="cases/demo/case.toml"
out_dir="output/demo"
analysis=analysis/freeboard-analysis
"$build_dir/freeboard" check "$case_file"
"$build_dir/freeboard" run "$case_file" --out "$out_dir"
for snapshot in "$out_dir"/particles_0000{22,28}.h5 "$out_dir/final.h5"; do
  stem="$(basename "$snapshot" .h5)"
  "$analysis" plot-particles "$snapshot" "$out_dir/${stem}_particles.png"
  "$analysis" plot-voidage "$snapshot" "$out_dir/${stem}_voidage.png"
  "$analysis" plot-plif "$snapshot" "$out_dir/${stem}_plif.png" orifice_gas
done
"$analysis" animate-plif "$out_dir" "$out_dir/eruption" 0.15 0.3 orifice_gas 0.1 > /dev/null
echo "demo: outputs in $out_dir (open particles.xmf in ParaView; *_particles.png, *_voidage.png, *_plif.png;"
echo "      eruption/frame_*.png and eruption/plif.gif: the orifice gas through one eruption)"
