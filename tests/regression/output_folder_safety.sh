#!/usr/bin/env bash
# Nothing lost, nothing mixed: the output folder's lock (run/output_lock.hpp), a signal from the first
# instant of a run, and a write past the file-size limit (run/stop_signal.hpp).
#
# 1. A second run into the folder of a running one is refused at once (exit 2) naming the holder's pid;
#    after the holder is killed (SIGKILL), its stale lock is refused too, with the command that takes it
#    over, and that command resumes the run to its end.
# 2. SIGTERM at any moment of the set-up stops the run with exit 130, no temporary file and no lock
#    left; whatever checkpoint it wrote resumes to the end, bit for bit.
# 3. A write past `ulimit -f` fails with an error message (exit 1, not a silent SIGXFSZ death), run.log
#    says why, and the last checkpoint is kept byte for byte and resumes.
set -euo pipefail
freeboard="$(realpath "$1")"
work="$(mktemp -d)"
trap 'kill -9 $(jobs -p) 2>/dev/null || true; rm -rf "$work"' EXIT
source "$(dirname "$0")/small_dem_run.sh"
cd "$work"
write_small_dem_case case.toml 0.02 0.002
sed 's/end_time = 0.02/end_time = 5.0/' case.toml > long.toml

# 1. The lock.
"$freeboard" run long.toml --threads 1 --quiet > long.txt 2>&1 &
holder=$!
for attempt in $(seq 1 200); do [ -s out/particles_000001.h5 ] && break; sleep 0.05; done
[ -s out/run.lock ] || fail "a running run holds no out/run.lock"
set +e
"$freeboard" run case.toml --quiet > second.txt 2> second.err
code=$?
set -e
[ "$code" -eq 2 ] || fail "a second run into a held folder: exit code $code, expected 2"
grep -q "is in use by another run: pid $holder on host" second.err || fail "the refusal does not name the holder: $(cat second.err)"
kill -9 "$holder"
wait "$holder" 2>/dev/null || true
set +e
"$freeboard" run --resume out --quiet > /dev/null 2> stale.err
code=$?
set -e
[ "$code" -eq 2 ] || fail "resume over a stale lock: exit code $code, expected 2"
grep -q "has a stale lock out/run.lock of pid $holder" stale.err || fail "the stale lock is not reported: $(cat stale.err)"
grep -q "which is no longer running" stale.err || fail "the stale lock's holder is not said to be gone"
grep -q -- "run --resume out --quiet --take-over" stale.err || fail "no command to take the stale lock over"
"$freeboard" run --resume out case.toml --quiet --take-over > taken.txt 2> taken.err || fail "--take-over: $(cat taken.err)"
grep -q "status=finished" taken.txt || fail "the run taken over did not finish"
grep -q "took over the output folder's stale lock of pid $holder" out/run.log || fail "run.log does not say the lock was taken over"
[ ! -e out/run.lock ] || fail "a finished run left its lock"

# 2. SIGTERM during the set-up (a fill of 20000 particles) and the first steps; the resumed run ends
#    bit for bit where the run without a stop ends.
sed 's/count = 500/count = 20000/; s/end_time = 0.02/end_time = 0.0005/; s/0.02, 0.04, 0.0096/0.1, 0.2, 0.0096/' case.toml > big.toml
"$freeboard" run big.toml --out whole --threads 1 --quiet > /dev/null
for delay in 0.0 0.02 0.05 0.1 0.2; do
  rm -rf out
  "$freeboard" run big.toml --threads 1 --quiet > term.txt 2> term.err &
  pid=$!
  sleep "$delay"
  kill -TERM "$pid" 2>/dev/null || true
  set +e
  wait "$pid"
  code=$?
  set -e
  # 143 (the default death) only for a signal that came before main() could install the handlers,
  # which leaves no folder; 0 for one that came after the run had finished.
  if [ "$code" -eq 143 ] && [ ! -d out ]; then continue; fi
  [ "$code" -eq 130 ] || [ "$code" -eq 0 ] || fail "SIGTERM after ${delay} s: exit code $code, expected 130: $(cat term.err)"
  if [ -d out ]; then
    ! ls out | grep -q '\.tmp' || fail "SIGTERM after ${delay} s left a temporary file"
    [ ! -e out/run.lock ] || fail "SIGTERM after ${delay} s left the lock"
    if [ -e out/checkpoint.h5 ]; then
      "$freeboard" run --resume out --quiet > resumed.txt 2>&1 || fail "resume after SIGTERM at ${delay} s: $(cat resumed.txt)"
      grep -q "status=finished" resumed.txt || fail "resume after SIGTERM at ${delay} s did not finish"
      same_particles whole/final.h5 out/final.h5 || fail "resume after SIGTERM at ${delay} s is not bit for bit"
    fi
  fi
done

# 3. The file-size limit: a checkpoint of 500 particles is about 200 kB, the limit 30 kB.
rm -rf out
"$freeboard" run case.toml --quiet > /dev/null
cp out/checkpoint.h5 kept.h5
sed 's/end_time = 0.02/end_time = 0.03/' case.toml > longer.toml
set +e
(ulimit -f 30; "$freeboard" run --resume out longer.toml --quiet > limited.txt 2> limited.err)
code=$?
set -e
[ "$code" -eq 1 ] || fail "a write past ulimit -f: exit code $code, expected 1: $(cat limited.err)"
grep -q "File too large" limited.err || fail "no error message for the write past the limit: $(cat limited.err)"
grep -q "^stop: error: .*File too large" out/run.log || fail "run.log does not say why the run ended"
cmp -s out/checkpoint.h5 kept.h5 || fail "the last good checkpoint was not kept"
! ls out | grep -q '\.tmp' || fail "the failed write left a temporary file"
[ ! -e out/run.lock ] || fail "the failed run left its lock"
"$freeboard" run --resume out longer.toml --quiet > after.txt || fail "resume after the failed write"
grep -q "status=finished" after.txt || fail "resume after the failed write did not finish"
echo "output_folder_safety=passed"
