#!/usr/bin/env bash
# What the choice of the normal damping (contact.damping, docs/model.md §3a) changes on the reference
# bed: the fluidisation curve's U_mf, and the bed height and bubble rise velocity of the 5.64 m/s jet
# case over the same window, with "calibrated" (the default) against "continuous" (the reference
# paper's plain scheme), both from the same settled bed (cases/paper-bed/settle.toml).
#
# Each case is cases/paper-bed/fluidisation.toml or jet-5.64.toml with only contact.damping,
# output.directory and (for the jet) run.end_time changed; the two variants of a case run side by side
# on one thread each. A variant whose log says status=finished is skipped, one with a checkpoint is
# resumed, so the script can be stopped (SIGTERM) and started again.
# Prints key=value lines, one block per variant, and for the jet the comparison of compare_windows.py.
# Usage: studies/damping-choice/run.sh [fluidisation|jet ...]   (default: both)
#        JET_END_TIME=0.35 by default: the start-up bubble's growth and first rise, 0.3 s of jet.
set -euo pipefail
cd "$(dirname "$0")/../.."
bed=output/paper-bed/settle/final.h5
out=output/damping-choice
jet_end_time="${JET_END_TIME:-0.35}"
[ -f "$bed" ] || { echo "damping-choice: no settled bed $bed (build/freeboard run cases/paper-bed/settle.toml)" >&2; exit 2; }
[ -x build/freeboard ] || { echo "damping-choice: no build/freeboard (make build first)" >&2; exit 2; }
mkdir -p "$out/cases"
binary="$(mktemp /tmp/freeboard-damping.XXXXXX)"
install -m 755 build/freeboard "$binary"
children=()
stop() {
  for child in "${children[@]}"; do kill -TERM "$child" 2>/dev/null || true; done
  wait || true
  rm -f "$binary"
  exit 0
}
trap stop TERM INT

# Writes the variant's case: the source with contact.damping, output.directory and (jet) end_time set.
write_variant() {
  local source="$1" name="$2" damping="$3" end_time="$4"
  sed -e "s|^directory = .*|directory = \"$out/$name\"|" \
      -e "s|^\[contact\]$|[contact]\ndamping = \"$damping\"|" \
      ${end_time:+-e "s|^end_time = .*|end_time = $end_time|"} \
      "$source" > "$out/cases/$name.toml"
}

# Runs (or resumes, or skips) one variant on one thread, in the background.
start_variant() {
  local name="$1"
  local log="$out/$name.log"
  if [ -f "$log" ] && [ "$(grep '^status=' "$log" | tail -1)" = "status=finished" ]; then return; fi
  if [ -f "$out/$name/checkpoint.h5" ]; then
    OMP_WAIT_POLICY=passive "$binary" run --threads 1 --quiet --take-over --resume "$out/$name" "$out/cases/$name.toml" >> "$log" 2>&1 &
  else
    OMP_WAIT_POLICY=passive "$binary" run --threads 1 --quiet "$out/cases/$name.toml" > "$log" 2>&1 &
  fi
  children+=($!)
}

run_pair() {
  local case="$1" end_time="$2"
  for damping in calibrated continuous; do
    write_variant "cases/paper-bed/$case.toml" "$case-$damping" "$damping" "$end_time"
    start_variant "$case-$damping"
  done
  wait
  children=()
}

summarise() {
  local case="$1"
  for damping in calibrated continuous; do
    echo "variant=$case-$damping"
    if [ "$case" = fluidisation ]; then
      analysis/freeboard-analysis fluidisation-curve "$out/$case-$damping" "$out/$case-$damping-curve"
    else
      analysis/freeboard-analysis bubble-statistics "$out/$case-$damping" "$out/$case-$damping-bubbles" 0.05 "$jet_end_time" 1.86
    fi
  done
}

cases=("$@")
[ ${#cases[@]} -eq 0 ] && cases=(fluidisation jet)
for case in "${cases[@]}"; do
  case "$case" in
    fluidisation) run_pair fluidisation "" ;;
    jet) run_pair jet-5.64 "$jet_end_time" ;;
    *) echo "damping-choice: unknown case $case (fluidisation or jet)" >&2; exit 2 ;;
  esac
done
rm -f "$binary"
for case in "${cases[@]}"; do summarise "$([ "$case" = jet ] && echo jet-5.64 || echo fluidisation)"; done
for case in "${cases[@]}"; do
  [ "$case" = jet ] && /usr/bin/python3 studies/damping-choice/compare_windows.py "$out/jet-5.64-calibrated" "$out/jet-5.64-continuous"
done
