#!/usr/bin/env bash
# Every table and figure of docs/validation.md from the paper-bed runs as they stand: the statement
# table and Figs. 5a/5b, bubble statistics per jet velocity, and for the 5.64 m/s run the eruption
# classes, the eps_b x c_th scan, the PLIF-like picture of each class found, the vortices and their
# statistics. Runs that have not reached their end (3.0 s) are skipped, so that no partial window gets
# into the page; each step prints its key=value lines into docs/validation/*.txt so the numbers quoted
# in the page can be checked.
# Usage: studies/paper-bed-validation/validation-outputs.sh [BINARY]   (default build/freeboard; run it
#        with the runs paused or beside them, it reads only finished files)
#        studies/paper-bed-validation/validation-outputs.sh [BINARY] --progress
# The eruption outputs of the long 5.64 m/s run as it stands, stopped (so that its gas frames are
# complete up to its checkpoint), into docs/validation/progress/from-T/ and
# docs/paper-bed/progress/from-T/, T the time of the run folder's first gas frame: the state of the
# run that is committed, which survives the loss of the machine's output/ (docs/validation.md).
# A run carried to a new machine by its compact checkpoint (carry-runs.sh) has only the frames
# written since, so each machine's stretch of the run, a segment, keeps its own folder; the segments'
# eruptions, with the frozen ones of earlier realizations (progress/realization-N/), are then pooled
# (`freeboard pool eruptions`, the threshold scan pair by pair, and `freeboard pool vortices`) into
# docs/validation/progress/pooled/. On a machine without the long run (a new one, or one still settling
# its bed) only the pooling is redone, from what is committed.
set -euo pipefail
cd "$(dirname "$0")/../.."
study=studies/paper-bed-validation
analysis=analysis/freeboard-analysis   # the product's analysis commands
export PYTHONPATH="$PWD/analysis${PYTHONPATH:+:$PYTHONPATH}"   # the study's scripts import its reader
progress=0
arguments=()
for argument in "$@"; do
  if [ "$argument" = --progress ]; then progress=1; else arguments+=("$argument"); fi
done
freeboard="${arguments[0]:-build/freeboard}"
python=/usr/bin/python3
interstitial_umf=1.86   # u_i of this bed (docs/paper-bed.md)
jet_x=0.10005 orifice_width=0.00984   # the central orifice of cases/paper-bed/jet-5.64.toml [m]
particle_diameter=1.2e-3   # d_p of cases/paper-bed/jet-5.64.toml [m]
out=docs/validation
figures=docs/paper-bed
[ -x "$freeboard" ] || { echo "validation-outputs: no binary $freeboard (make build first)" >&2; exit 2; }

# The number of a run folder's first gas frame: 0, unless the run was carried over to this machine.
first_gas_frame() {
  local name
  name=$(cd "$1" && ls gas_[0-9]*.h5 | sort | head -1)
  name=${name#gas_}
  echo $((10#${name%.h5}))
}
# The time of gas frame NUMBER of run folder RUN [s]: gas_frame_time RUN NUMBER.
gas_frame_time() {
  $python -c "import sys; from freeboard_analysis.freeboard_h5 import read_gas_time; print(read_gas_time(sys.argv[1]))" \
    "$(printf "%s/gas_%06d.h5" "$1" "$2")"
}

# The eruption table and release classes of one jet velocity's run (analyse eruptions).
eruption_table() {
  local run=output/paper-bed/jet-$1
  "$freeboard" analyse eruptions "$run" --interstitial-velocity "$interstitial_umf" --quiet > "$out/eruptions-jet-$1.txt"
  cp "$run/from-snapshots/eruptions.csv" "$out/eruptions-jet-$1.csv"
  cp "$run/from-snapshots/release_classes.csv" "$out/release-classes-jet-$1.csv"
}

# The eruption outputs of the 5.64 m/s run, after its eruption table: the threshold scan, the PLIF picture of each
# class, the dome velocity before each eruption, the surface layer after it, the vortices and their statistics.
eruption_outputs() {
  local run=output/paper-bed/jet-5.64
  # A run still in its start-up (--progress early in the run) has no eruption yet.
  if [ "$(tail -n +2 "$run/from-snapshots/eruptions.csv" | wc -l)" -eq 0 ]; then
    echo "eruptions_jet_5.64=0: no eruption yet, nothing more to analyse"
    return
  fi
  $python $study/eruption_threshold_scan.py "$freeboard" "$run" "$run/from-snapshots/scan" "$interstitial_umf" \
    > "$out/eruption-scan-jet-5.64.txt"
  cp "$run/from-snapshots/scan/threshold_scan.csv" "$out/eruption-scan-jet-5.64.csv"
  # Each pair's eruption table too, so that segments can be pooled pair by pair (freeboard pool eruptions).
  mkdir -p "$out/eruption-scan-jet-5.64"
  for pair in "$run/from-snapshots/scan"/*/; do
    cp "$pair/eruptions.csv" "$out/eruption-scan-jet-5.64/$(basename "$pair")-eruptions.csv"
  done
  $analysis plot-eruption-plif "$run" "$run/from-snapshots/eruptions.csv" "$figures/jet-5.64-plif" --per-class \
    > "$out/plif-jet-5.64.txt"
  # The paper's dome statement on every eruption: the gas along the dome in the last frame before t_e.
  echo "eruption,eruption_time_s,frame_time_s,dome_cells,mean_speed_m_per_s,speed_variation,mean_angle_to_radial_deg" \
    > "$out/dome-velocity-jet-5.64.csv"
  local first_frame
  first_frame=$(first_gas_frame "$run")
  first_frame_time=$(gas_frame_time "$run" "$first_frame")
  frame_interval=$($python -c "print($(gas_frame_time "$run" $((first_frame + 1))) - $first_frame_time)")
  tail -n +2 "$run/from-snapshots/eruptions.csv" | while IFS=, read -r eruption track time rest; do
    frame=$($python -c "print($first_frame + round(($time - $first_frame_time) / $frame_interval) - 1)")
    [ "$frame" -ge "$first_frame" ] || continue
    values=$($python $study/dome_velocity.py "$(printf "%s/gas_%06d.h5" "$run" "$frame")" "/tmp/dome-velocity-$eruption")
    value() { echo "$values" | grep "^$1=" | cut -d= -f2; }
    echo "$eruption,$time,$(value time_s),$(value dome_cells),$(value mean_speed_m_per_s),$(value speed_variation),$(value mean_angle_to_radial_deg)" \
      >> "$out/dome-velocity-jet-5.64.csv"
  done
  # The reference's "thin acetone layer": the tracer lying on the surface beside the dome after each eruption.
  $python $study/surface_layer.py "$run" "$run/from-snapshots/eruptions.csv" "$particle_diameter" \
    "$out/surface-layer-jet-5.64.csv" > "$out/surface-layer-jet-5.64.txt"
  "$freeboard" analyse vortices "$run" --eruptions "$run/from-snapshots/eruptions.csv" --quiet > "$out/vortices-jet-5.64.txt"
  $python $study/vortex_statistics.py "$run/from-snapshots" "$run" "$out/vortex-statistics-jet-5.64" \
    > "$out/vortex-statistics-jet-5.64.txt"
  cp "$run/from-snapshots/eruption_vortices.csv" "$out/eruption-vortices-jet-5.64.csv"
}

if [ "$progress" = 1 ]; then
  if pgrep -f "jet-5.64-long.toml" > /dev/null; then
    echo "validation-outputs: jet-5.64-long is running; stop it first (kill -TERM paper-bed-study.sh)" >&2
    exit 2
  fi
  run=output/paper-bed/jet-5.64
  if [ -f "$run/checkpoint.h5" ]; then
    segment=from-$(printf %.3f "$(gas_frame_time "$run" "$(first_gas_frame "$run")")")s
    out=docs/validation/progress/$segment figures=docs/paper-bed/progress/$segment
    mkdir -p "$out" "$figures"
    eruption_table 5.64
    eruption_outputs
  else
    echo "segment=none: no long run in $run, pooling what is committed"
  fi
  # Every sample so far as one: the eruptions with a complete window after the start-up (t_e >= 1.0 s),
  # the count that the eruption statistics need to reach 20; the same for the threshold scan, pair by pair, and for
  # the toroidal-vortex signature. The samples are the frozen tables of the earlier realizations (runs
  # of the same case, each from its own settled bed, lost with their machines:
  # progress/realization-N/README.md) and every segment of the current run that has reached its first
  # eruption (a segment still in its start-up has no eruption, and so no scan or vortex table). Both pools get the samples in one order, so that their table
  # numbers name the same sample (listed in pooled/tables.csv) and eruption_rows.py can join them.
  pooled=docs/validation/progress/pooled
  samples=(docs/validation/progress/realization-*)
  for segment in docs/validation/progress/from-*; do
    if [ -f "$segment/eruption-vortices-jet-5.64.csv" ]; then samples+=("$segment"); fi
  done
  mkdir -p "$pooled"
  { echo "table,sample"; for k in "${!samples[@]}"; do echo "$k,${samples[$k]}"; done; } > "$pooled/tables.csv"
  "$freeboard" pool eruptions "$pooled" "${samples[@]/%//eruptions-jet-5.64.csv}" \
    --from 1.0 --interstitial-velocity "$interstitial_umf" > docs/validation/progress/pooled.txt
  "$freeboard" pool vortices "$pooled" "${samples[@]/%//eruption-vortices-jet-5.64.csv}" --from 1.0 \
    > docs/validation/progress/pooled-vortices.txt
  $python $study/eruption_rows.py "$pooled/eruptions.csv" "$pooled/eruption_vortices.csv" "$pooled/eruptions.md" \
    > /dev/null
  # Whether the pooled releases lean toward the jet's axis (the explanation of docs/validation.md).
  $python $study/release_jet_axis.py "$pooled/eruptions.csv" "$jet_x" "$orifice_width" "$pooled/jet_axis.csv" \
    > docs/validation/progress/pooled-jet-axis.txt
  # Realization 1's per-pair scan tables were not kept: the pooled scan holds the samples that kept theirs.
  scans=""
  for sample in "${samples[@]}"; do
    if [ -d "$sample/eruption-scan-jet-5.64" ]; then scans="${scans:+$scans,}$sample/eruption-scan-jet-5.64"; fi
  done
  if [ -n "$scans" ]; then
    $python $study/eruption_threshold_scan.py "$freeboard" --pool "$scans" "$pooled/scan" "$interstitial_umf" --from 1.0 \
      > docs/validation/progress/pooled-scan.txt
  fi
  echo "pooled_eruptions=$(sed -n 's/^eruptions=//p' docs/validation/progress/pooled.txt)"
  [ ! -f "$run/checkpoint.h5" ] || echo "output=$out"
  exit 0
fi
mkdir -p "$out" "$figures"

# A run's log says status=finished once it reached its end time (a run taken further by jet-5.64-long
# keeps its own log, jet-5.64-long.log).
finished() { grep -q '^status=finished' "output/paper-bed/jet-$1.log" 2>/dev/null; }
velocities=()
for velocity in 3.64 5.64 8.64; do
  finished "$velocity" && velocities+=("$velocity")
done
# The 5.64 m/s eruption tables and the eruption outputs come from the run in output/paper-bed/jet-5.64
# once it is complete: taken on by jet-5.64-long (resumed past 3.0 s, or started afresh on a machine
# without the first run's files), they wait until that run has finished too, since its directory holds
# gas frames that are still being written.
eruptions_ready() {
  if [ "$1" != 5.64 ]; then finished "$1"
  elif [ -f output/paper-bed/jet-5.64-long.log ]; then finished 5.64-long
  else finished 5.64; fi
}
eruption_velocities=()
for velocity in 3.64 5.64 8.64; do
  if eruptions_ready "$velocity"; then
    eruption_velocities+=("$velocity")
  elif [ "$velocity" = 5.64 ] && [ -f output/paper-bed/jet-5.64-long.log ]; then
    echo "eruptions_jet_5.64=kept: jet-5.64-long in progress"
  fi
done

# The eruption tables first: the statement table counts the eruptions of the window from them, all
# three velocities by the same analysis.
for velocity in "${eruption_velocities[@]}"; do eruption_table "$velocity"; done

if eruptions_ready 5.64; then eruption_outputs; fi

# The three-velocity comparison over one window, 1.0-3.0 s: a run resumed past its end at 3.0 s
# (jet-5.64-long) has kept that window's averages as averages-1.0-3.0s.h5.
window_averages() {
  local directory="output/paper-bed/jet-$1"
  if [ -f "$directory/averages-1.0-3.0s.h5" ]; then echo "$directory/averages-1.0-3.0s.h5"; else echo "$directory/averages.h5"; fi
}
if [ ${#velocities[@]} -gt 0 ]; then
  runs=() profiles=() bubble_runs=()
  for velocity in "${velocities[@]}"; do
    directory="output/paper-bed/jet-$velocity"
    averages="$(window_averages "$velocity")"
    runs+=("$velocity=$directory=$averages")
    profiles+=("$velocity=$averages")
    bubble_runs+=("$velocity=$directory")
    $analysis plot-average-gas "$averages" "$figures/fig5a-jet-$velocity" 0.4 \
      > "$out/fig5a-jet-$velocity.txt"
    $analysis bubble-statistics "$directory" "$figures/bubbles-jet-$velocity" 1.0 3.0 "$interstitial_umf" \
      > "$out/bubbles-jet-$velocity.txt"
    # The freeboard wall-centre difference over four half-second parts of the window, from the gas frames.
    $python $study/freeboard_profile_windows.py "$directory" 1.0 3.0 4 "$out/freeboard-parts-jet-$velocity" \
      > "$out/freeboard-parts-jet-$velocity.txt"
  done
  $python $study/validation_table.py "$out/statements" "$interstitial_umf" "${runs[@]}" > "$out/statements.txt"
  $analysis plot-velocity-profiles 0.28 "$figures/fig5b" "${profiles[@]}" > "$out/fig5b.txt"
  $python $study/bubble_summary.py "$figures/bubbles-summary" 1.0 3.0 "$interstitial_umf" "${bubble_runs[@]}" \
    > "$out/bubbles-summary.txt"
fi

echo "output=$out"
