#!/usr/bin/env bash
# The order in which paper-bed-study.sh runs the reference-bed runs, with a stand-in for
# paper-bed-runs.sh that sleeps instead of simulating: the bed is settled first where it is
# missing, both cores stay busy (the long run starts on the free core when the first velocity run
# ends, and on both when the second does), a SIGTERM stops every run, and a failed run stops the
# session with exit code 1; a long run carried over in the study's carry/ needs no settled bed.
# Usage: paper_bed_study_test.sh SESSION_SCRIPT
set -euo pipefail
session_script="$1"
root="$(mktemp -d)"
trap 'rm -rf "$root"' EXIT
study="$root/studies/paper-bed-validation"
mkdir -p "$study" "$root/output/paper-bed"
cp "$session_script" "$study/paper-bed-study.sh"
# The stand-in: `--threads N NAME` sleeps DURATION_<NAME> seconds and logs status=finished, or
# status=stopped on SIGTERM; with FAIL=NAME it exits 1 instead. A finished settle leaves its bed.
# Events go to $root/events.
cat > "$study/paper-bed-runs.sh" <<'STANDIN'
#!/usr/bin/env bash
cd "$(dirname "$0")/../.."
threads="$2" name="$3"
log="output/paper-bed/jet-$name.log"
[ "$name" = settle ] && log=output/paper-bed/settle.log
if grep -q '^status=finished' "$log" 2>/dev/null; then exit 0; fi
duration_name="DURATION_${name//[.-]/_}"
echo "start $name $threads" >> events
sleep "${!duration_name}" &
child=$!
trap 'kill $child; echo status=stopped >> "$log"; echo "stop $name" >> events; exit 0' TERM
wait $child
[ "${FAIL:-}" = "$name" ] && exit 1
echo status=finished >> "$log"
[ "$name" = settle ] && mkdir -p output/paper-bed/settle && touch output/paper-bed/settle/final.h5
echo "finish $name" >> events
STANDIN
chmod +x "$study/"*.sh
failures=0
expect() {   # expect WHAT EXPECTED ACTUAL
  if [ "$2" != "$3" ]; then
    echo "FAIL: $1"; echo "  expected: $2" | tr '\n' ' '; echo; echo "  got:      $3" | tr '\n' ' '; echo
    failures=$((failures + 1))
  fi
}
# A fresh state with the settled bed in place (the velocity cases of 1-4), or without it (5).
fresh() {
  rm -rf "$root/events" "$root/output/paper-bed/"*
  mkdir -p "$root/output/paper-bed/settle" && touch "$root/output/paper-bed/settle/final.h5"
}

# 1. Both velocity runs from the start: 3.64 ends first (1 s), the long run takes its core, then runs
#    on two threads once 8.64 ends (2 s). (The stand-in's long run sleeps its whole duration again.)
fresh
DURATION_3_64=1 DURATION_8_64=2 DURATION_5_64_long=3 bash "$study/paper-bed-study.sh" 3.64 8.64 > /dev/null
expect "the long run fills the free core, then both" \
  "$(printf 'start 3.64 1\nstart 8.64 1\nfinish 3.64\nstart 5.64-long 1\nfinish 8.64\nstop 5.64-long\nstart 5.64-long 2\nfinish 5.64-long')" \
  "$(sed -n '1,2p' "$root/events" | sort; sed -n '3,$p' "$root/events")"

# 2. One velocity run left: the long run starts beside it at once.
fresh
echo status=finished > "$root/output/paper-bed/jet-8.64.log"
DURATION_3_64=0.5 DURATION_5_64_long=2 bash "$study/paper-bed-study.sh" 3.64 8.64 > /dev/null
expect "one velocity run left" \
  "$(printf 'start 3.64 1\nstart 5.64-long 1\nfinish 3.64\nstop 5.64-long\nstart 5.64-long 2\nfinish 5.64-long')" \
  "$(sed -n '1,2p' "$root/events" | sort; sed -n '3,$p' "$root/events")"

# 3. SIGTERM stops every run and the session ends with 0.
fresh
DURATION_3_64=5 DURATION_8_64=5 DURATION_5_64_long=5 bash "$study/paper-bed-study.sh" 3.64 8.64 > "$root/out" &
session=$!
sleep 1
kill -TERM "$session"
code=0; wait "$session" || code=$?
expect "SIGTERM: exit code" 0 "$code"
expect "SIGTERM: every run stopped" "$(printf 'stop 3.64\nstop 8.64')" "$(grep '^stop' "$root/events" | sort)"
expect "SIGTERM: reported" "session=stopped" "$(tail -1 "$root/out")"

# 4. A run that fails stops the others and the session ends with 1.
fresh
code=0
FAIL=3.64 DURATION_3_64=0.5 DURATION_8_64=5 DURATION_5_64_long=5 bash "$study/paper-bed-study.sh" 3.64 8.64 > /dev/null 2>&1 || code=$?
expect "failure: exit code" 1 "$code"
expect "failure: the other run stopped, no long run" "$(printf 'start 3.64 1\nstart 8.64 1\nstop 8.64')" \
  "$(sed -n '1,2p' "$root/events" | sort; sed -n '3,$p' "$root/events")"

# 5. A fresh checkout with no velocity run named: the bed is settled on two threads, then the long run
#    runs on two.
fresh
rm -rf "$root/output/paper-bed/settle"
DURATION_settle=0.5 DURATION_5_64_long=0.5 bash "$study/paper-bed-study.sh" > /dev/null
expect "settle first, then the long run alone" \
  "$(printf 'start settle 2\nfinish settle\nstart 5.64-long 2\nfinish 5.64-long')" "$(cat "$root/events")"

# 6. A fresh checkout whose long run was carried over (its compact checkpoint in the study's carry/): no settle,
#    the long run continues on two threads at once.
fresh
rm -rf "$root/output/paper-bed/settle"
mkdir -p "$study/carry/paper-bed" && touch "$study/carry/paper-bed/jet-5.64.h5"
DURATION_5_64_long=0.5 bash "$study/paper-bed-study.sh" > /dev/null
expect "carried long run: no settle" "$(printf 'start 5.64-long 2\nfinish 5.64-long')" "$(cat "$root/events")"
rm -rf "$study/carry"

# 7. A velocity that is not one of the runs: exit code 2, nothing started.
fresh
code=0
bash "$study/paper-bed-study.sh" 4.2 > /dev/null 2>&1 || code=$?
expect "unknown velocity: exit code" 2 "$code"
expect "unknown velocity: nothing started" "" "$(cat "$root/events" 2>/dev/null)"

if [ "$failures" -gt 0 ]; then echo "paper-bed session: $failures check(s) failed"; exit 1; fi
echo "paper-bed session: all checks passed"
