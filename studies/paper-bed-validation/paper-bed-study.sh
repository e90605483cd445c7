#!/usr/bin/env bash
# The reference-bed runs on a 2-core machine, keeping both cores busy, until they end or are stopped.
# On a machine without the settled bed (a fresh checkout: output/ is never committed) it first settles
# it (cases/paper-bed/settle.toml, two threads), unless the long run alone is to run and continues from
# a checkpoint (its own, or the compact one in this study's carry/). The velocity runs named on the
# command line then run side by side on one core each (two single-thread runs go about 1.2 times as
# fast as one after the other on two threads, cases/paper-bed/README.md); when the first of them
# reaches its end, the long 5.64 m/s run takes the free core; when all have, the long run runs on both
# cores (a resume with another thread count: it continues, but not bit for bit). With no velocity
# named the long run runs on both cores at once.
# Each run is picked up where it stopped (paper-bed-runs.sh). SIGTERM or Ctrl-C stops every
# running run cleanly with a checkpoint, and so does a run that stops or fails on its own.
# Usage: setsid nohup studies/paper-bed-validation/paper-bed-study.sh [VELOCITY ...] > /tmp/paper-bed-study.log 2>&1 &
#        (VELOCITY: 3.64 or 8.64)
set -euo pipefail
cd "$(dirname "$0")/../.."
study=studies/paper-bed-validation
for velocity in "$@"; do
  case "$velocity" in 3.64 | 8.64) ;; *) echo "paper-bed-study: no velocity run $velocity (3.64 or 8.64)" >&2; exit 2 ;; esac
done
declare -A queue_of=()   # the run of each running queue, by the queue's process id

start() {   # start THREADS NAME: a queue of that one run, in the background
  "$study/paper-bed-runs.sh" --threads "$1" "$2" &
  queue_of[$!]="$2"
}
stop_queue() {
  kill -TERM "$1" 2>/dev/null || true
  wait "$1" || true
  unset "queue_of[$1]"
}
stop_all() {   # stop_all [EXIT_CODE]
  for queue in "${!queue_of[@]}"; do stop_queue "$queue"; done
  echo "session=stopped"
  exit "${1:-0}"
}
# A trapped signal makes `wait` return at once, and the trap then runs.
trap stop_all TERM INT

log_of() { if [ "$1" = settle ]; then echo output/paper-bed/settle.log; else echo "output/paper-bed/jet-$1.log"; fi; }
finished() { [ "$(grep '^status=' "$(log_of "$1")" 2>/dev/null | tail -1)" = "status=finished" ]; }
long_run_queue() {
  for queue in "${!queue_of[@]}"; do
    if [ "${queue_of[$queue]}" = 5.64-long ]; then echo "$queue"; fi
  done
}
wait_for_one() {   # wait_for_one: waits for a queue to end, stops the session if it failed; prints its run
  local ended=""
  if ! wait -n -p ended "${!queue_of[@]}"; then
    echo "paper-bed-study: the queue of ${queue_of[$ended]} ended with an error" >&2
    unset "queue_of[$ended]"
    stop_all 1
  fi
  ended_run="${queue_of[$ended]}"
  unset "queue_of[$ended]"
}

# Every jet case starts from the settled bed (particles.initial_bed), unless it continues: the long
# run alone, carried over from its compact checkpoint ($study/carry/, carry-runs.sh) or
# resumed from its own, needs none.
long_run_continues() { [ -f "$study/carry/paper-bed/jet-5.64.h5" ] || [ -f output/paper-bed/jet-5.64/checkpoint.h5 ]; }
if [ ! -f output/paper-bed/settle/final.h5 ] && { [ $# -gt 0 ] || ! long_run_continues; }; then
  start 2 settle
  wait_for_one
  finished settle || { echo "session=stopping: settle stopped before its end"; stop_all; }
fi

velocity_runs_left=0
for velocity in "$@"; do
  if ! finished "$velocity"; then
    start 1 "$velocity"
    velocity_runs_left=$((velocity_runs_left + 1))
  fi
done
# One velocity run left leaves a core free.
if [ "$velocity_runs_left" -eq 1 ] && ! finished 5.64-long; then start 1 5.64-long; fi
while [ "$velocity_runs_left" -gt 0 ]; do
  wait_for_one
  finished "$ended_run" || { echo "session=stopping: jet-$ended_run stopped before its end"; stop_all; }
  [ "$ended_run" = 5.64-long ] || velocity_runs_left=$((velocity_runs_left - 1))
  if [ "$velocity_runs_left" -gt 0 ] && [ -z "$(long_run_queue)" ] && ! finished 5.64-long; then start 1 5.64-long; fi
done
# Every velocity run has reached its end: the long run on both cores.
long="$(long_run_queue)"
if [ -n "$long" ]; then stop_queue "$long"; fi
if ! finished 5.64-long; then start 2 5.64-long; fi
wait
echo "session=done"
