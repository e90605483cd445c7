#!/usr/bin/env bash
# Writes the compact checkpoint (src/io/compact_checkpoint.hpp) of each run folder given into this
# study's carry/<folder below output/>.h5 once its runs are stopped (too large to commit: keep it on
# storage that outlives the machine and bring it back into carry/; README.md, "Carrying a run"): a new
# machine has no output/ (it is never committed), and paper-bed-runs.sh then resumes the run from its
# carried checkpoint instead of starting it again. About 14-16 MB for the reference bed's 250,000 particles.
# Refuses while any `freeboard run` is going (a checkpoint may be mid-replacement: stop paper-bed-study.sh first).
# Usage: studies/paper-bed-validation/carry-runs.sh [BINARY] [RUN_DIR ...]   (default build/freeboard, output/paper-bed/jet-5.64)
# Prints key=value lines (those of `freeboard checkpoint compact`).
set -euo pipefail
cd "$(dirname "$0")/../.."
carry=studies/paper-bed-validation/carry
freeboard=build/freeboard
if [ $# -gt 0 ] && [ -x "$1" ] && [ ! -d "$1" ]; then freeboard="$1"; shift; fi
[ -x "$freeboard" ] || { echo "carry-runs: no binary $freeboard (make build first)" >&2; exit 2; }
[ $# -gt 0 ] || set -- output/paper-bed/jet-5.64
if pgrep -f "freeboard[^ ]* run " > /dev/null; then
  echo "carry-runs: a freeboard run is going; stop it first (kill -TERM paper-bed-study.sh)" >&2
  exit 2
fi
for directory in "$@"; do
  directory="${directory%/}"
  case "$directory" in output/*) ;; *) echo "carry-runs: $directory is not a run folder below output/" >&2; exit 2 ;; esac
  [ -f "$directory/checkpoint.h5" ] || { echo "carry-runs: no checkpoint in $directory" >&2; exit 2; }
  carried="$carry/${directory#output/}.h5"
  mkdir -p "$(dirname "$carried")"
  "$freeboard" checkpoint compact "$directory" "$carried"
done
