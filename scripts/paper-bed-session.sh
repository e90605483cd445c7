#!/usr/bin/env bash
# One working session of the reference-bed runs (issues 5 and 7) on the project's 2-core machine: the
# 3.64 and 8.64 m/s runs side by side on one core each (two single-thread runs go about 1.2 times as
# fast as one after the other on two threads, cases/paper-bed/README.md), then, once both have reached
# their end, the long 5.64 m/s run on both cores. Each run is picked up where it stopped
# (scripts/paper-bed-runs.sh). SIGTERM or Ctrl-C stops every running run cleanly with a checkpoint.
# Usage: setsid nohup scripts/paper-bed-session.sh > /tmp/paper-bed-session.log 2>&1 &
set -euo pipefail
cd "$(dirname "$0")/.."
queues=()
stop() {
  for queue in "${queues[@]}"; do kill -TERM "$queue" 2>/dev/null || true; done
  wait
  echo "session=stopped"
  exit 0
}
trap stop TERM INT

finished() { [ "$(grep '^status=' "output/paper-bed/jet-$1.log" 2>/dev/null | tail -1)" = "status=finished" ]; }

for velocity in 3.64 8.64; do
  scripts/paper-bed-runs.sh --threads 1 "$velocity" &
  queues+=($!)
done
# `wait` returns early when a trapped signal arrives; the trap then stops the queues.
for queue in "${queues[@]}"; do wait "$queue" || { echo "paper-bed-session: a queue ended with an error" >&2; exit 1; }; done
queues=()
for velocity in 3.64 8.64; do
  finished "$velocity" || { echo "session=stopped run=jet-$velocity"; exit 0; }
done
scripts/paper-bed-runs.sh --threads 2 5.64-long &
queues+=($!)
wait "${queues[@]}"
echo "session=done"
