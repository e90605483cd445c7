#!/usr/bin/env bash
# The reference-bed jet runs, one after another, each picked up where it stopped: a run
# whose log last says status=finished is skipped, one with a checkpoint is resumed, the others start.
# Meant to be started in the background; SIGTERM (or Ctrl-C) stops the current run cleanly with a
# checkpoint and ends the queue.
# Usage: studies/paper-bed-validation/paper-bed-runs.sh [--threads N] [NAME ...]   (default: 2 threads; 5.64 3.64 8.64)
# NAME picks cases/paper-bed/jet-NAME.toml (a velocity, or 5.64-long, which takes on the 5.64 m/s run's
# folder) with the log output/paper-bed/jet-NAME.log, or is settle: cases/paper-bed/settle.toml, the bed
# every jet case starts from, with the log output/paper-bed/settle.log. The run folder is the case's
# output.directory.
# A run whose folder has no checkpoint but whose compact checkpoint lies in this study's carry/ folder
# (a new machine: output/ is never committed; carry-runs.sh, src/io/compact_checkpoint.hpp) is
# resumed from that: it continues the same state, not bit for bit, its gas frames numbered on.
# The binary is copied first, so that rebuilding build/ while the queue runs does not touch it.
set -euo pipefail
cd "$(dirname "$0")/../.."
carry=studies/paper-bed-validation/carry
threads=2
names=()
while [ $# -gt 0 ]; do
  case "$1" in
    --threads) threads="$2"; shift 2 ;;
    -*) echo "paper-bed-runs: unknown option $1" >&2; exit 2 ;;
    *) names+=("$1"); shift ;;
  esac
done
[ ${#names[@]} -eq 0 ] && names=(5.64 3.64 8.64)

[ -x build/freeboard ] || { echo "paper-bed-runs: no build/freeboard (make build first)" >&2; exit 2; }
binary="$(mktemp /tmp/freeboard-queue.XXXXXX)"
install -m 755 build/freeboard "$binary"
child=""
stop() {
  [ -n "$child" ] && kill -TERM "$child" 2>/dev/null && wait "$child" || true
  rm -f "$binary"
  exit 0
}
trap stop TERM INT

for name in "${names[@]}"; do
  if [ "$name" = settle ]; then
    case_file=cases/paper-bed/settle.toml log=output/paper-bed/settle.log
  else
    case_file="cases/paper-bed/jet-${name}.toml" log="output/paper-bed/jet-${name}.log"
  fi
  [ -f "$case_file" ] || { echo "paper-bed-runs: no case $case_file" >&2; exit 2; }
  directory="$(sed -n 's/^directory = "\(.*\)"$/\1/p' "$case_file")"
  [ -n "$directory" ] || { echo "paper-bed-runs: $case_file has no output.directory" >&2; exit 2; }
  mkdir -p output/paper-bed
  if [ -f "$log" ] && [ "$(grep '^status=' "$log" | tail -1)" = "status=finished" ]; then
    echo "run=${name} state=finished"
    continue
  fi
  state=started
  carried="$carry/${directory#output/}.h5"
  if [ ! -f "$directory/checkpoint.h5" ] && [ -f "$carried" ]; then
    mkdir -p "$directory"
    cp "$carried" "$directory/checkpoint.h5"
    state=carried
  elif [ -f "$directory/checkpoint.h5" ]; then
    state=resumed
  fi
  if [ "$state" = started ]; then
    arguments=("$case_file")
  else
    # A lock left by this queue's own run, killed with the machine, is taken over; a live run's lock
    # still refuses the resume (src/run/output_lock.hpp).
    arguments=("$case_file" --resume "$directory" --take-over)
  fi
  echo "run=${name} state=$state threads=$threads"
  OMP_WAIT_POLICY=passive "$binary" run "${arguments[@]}" --threads "$threads" --quiet >> "$log" 2>&1 &
  child=$!
  wait "$child" || { echo "paper-bed-runs: ${name} ended with an error, see $log" >&2; rm -f "$binary"; exit 1; }
  child=""
  # A run stopped from outside (its own SIGTERM) is not finished: the queue ends there, to resume it next time.
  if [ "$(grep '^status=' "$log" | tail -1)" != "status=finished" ]; then
    echo "run=${name} state=stopped"
    break
  fi
done
rm -f "$binary"
