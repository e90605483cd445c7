#!/usr/bin/env bash
# One working session of the reference-bed runs (issues 5 and 7) on the project's 2-core machine,
# keeping both cores busy: the 3.64 and 8.64 m/s runs side by side on one core each (two single-thread
# runs go about 1.2 times as fast as one after the other on two threads, cases/paper-bed/README.md);
# when the first of them reaches its end, the long 5.64 m/s run on the free core; when both have, the
# long run on both cores (a resume with another thread count: it continues, but not bit for bit).
# Each run is picked up where it stopped (scripts/paper-bed-runs.sh). SIGTERM or Ctrl-C stops every
# running run cleanly with a checkpoint, and so does a run that stops or fails on its own.
# Usage: setsid nohup scripts/paper-bed-session.sh > /tmp/paper-bed-session.log 2>&1 &
set -euo pipefail
cd "$(dirname "$0")/.."
declare -A queue_of=()   # the run of each running queue, by the queue's process id

start() {   # start THREADS NAME: a queue of that one run, in the background
  scripts/paper-bed-runs.sh --threads "$1" "$2" &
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

finished() { [ "$(grep '^status=' "output/paper-bed/jet-$1.log" 2>/dev/null | tail -1)" = "status=finished" ]; }
long_run_queue() {
  for queue in "${!queue_of[@]}"; do
    if [ "${queue_of[$queue]}" = 5.64-long ]; then echo "$queue"; fi
  done
}

velocity_runs_left=0
for velocity in 3.64 8.64; do
  if ! finished "$velocity"; then
    start 1 "$velocity"
    velocity_runs_left=$((velocity_runs_left + 1))
  fi
done
# One velocity run left leaves a core free.
if [ "$velocity_runs_left" -eq 1 ] && ! finished 5.64-long; then start 1 5.64-long; fi
while [ "$velocity_runs_left" -gt 0 ]; do
  ended=""
  if ! wait -n -p ended "${!queue_of[@]}"; then
    echo "paper-bed-session: the queue of jet-${queue_of[$ended]} ended with an error" >&2
    unset "queue_of[$ended]"
    stop_all 1
  fi
  name="${queue_of[$ended]}"
  unset "queue_of[$ended]"
  finished "$name" || { echo "session=stopping: jet-$name stopped before its end"; stop_all; }
  [ "$name" = 5.64-long ] || velocity_runs_left=$((velocity_runs_left - 1))
  if [ "$velocity_runs_left" -gt 0 ] && [ -z "$(long_run_queue)" ] && ! finished 5.64-long; then start 1 5.64-long; fi
done
# Both velocity runs have reached their end: the long run on both cores.
long="$(long_run_queue)"
if [ -n "$long" ]; then stop_queue "$long"; fi
if ! finished 5.64-long; then start 2 5.64-long; fi
wait
echo "session=done"
