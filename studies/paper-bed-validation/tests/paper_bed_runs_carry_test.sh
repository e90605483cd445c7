#!/usr/bin/env bash
# How paper-bed-runs.sh picks up a run, with a stand-in for the binary that records its arguments: a
# run folder's own checkpoint is resumed; without one, the compact checkpoint in the study's carry/
# (carry-runs.sh) is copied in and resumed; with neither, the run starts.
# Usage: paper_bed_runs_carry_test.sh RUNS_SCRIPT
set -euo pipefail
runs_script="$1"
root="$(mktemp -d)"
trap 'rm -rf "$root"' EXIT
study="$root/studies/paper-bed-validation"
mkdir -p "$study" "$root/build" "$root/cases/paper-bed"
cp "$runs_script" "$study/paper-bed-runs.sh"
printf '[output]\ndirectory = "output/paper-bed/jet-5.64"\n' > "$root/cases/paper-bed/jet-5.64-long.toml"
# The stand-in binary: records its arguments and ends the run.
cat > "$root/build/freeboard" <<STANDIN
#!/usr/bin/env bash
echo "\$*" > "$root/arguments"
echo status=finished
STANDIN
chmod +x "$study/paper-bed-runs.sh" "$root/build/freeboard"
failures=0
expect() {   # expect WHAT EXPECTED ACTUAL
  if [ "$2" != "$3" ]; then
    echo "FAIL: $1"; echo "  expected: $2"; echo "  got:      $3"
    failures=$((failures + 1))
  fi
}
fresh() { rm -rf "$root/output" "$study/carry" "$root/arguments"; }
pick_up() { (cd "$root" && studies/paper-bed-validation/paper-bed-runs.sh --threads 2 5.64-long | head -1); }

# 1. Only the carried checkpoint: copied into the run folder and resumed.
fresh
mkdir -p "$study/carry/paper-bed" && echo carried > "$study/carry/paper-bed/jet-5.64.h5"
expect "carried: reported" "run=5.64-long state=carried threads=2" "$(pick_up)"
expect "carried: copied in" carried "$(cat "$root/output/paper-bed/jet-5.64/checkpoint.h5")"
expect "carried: resumed" \
  "run cases/paper-bed/jet-5.64-long.toml --resume output/paper-bed/jet-5.64 --take-over --threads 2 --quiet" \
  "$(cat "$root/arguments")"

# 2. The folder's own checkpoint wins over the carried one, which stays unused.
fresh
mkdir -p "$study/carry/paper-bed" "$root/output/paper-bed/jet-5.64"
echo carried > "$study/carry/paper-bed/jet-5.64.h5"
echo own > "$root/output/paper-bed/jet-5.64/checkpoint.h5"
expect "own checkpoint: reported" "run=5.64-long state=resumed threads=2" "$(pick_up)"
expect "own checkpoint: kept" own "$(cat "$root/output/paper-bed/jet-5.64/checkpoint.h5")"

# 3. Neither: the run starts.
fresh
expect "nothing to continue: reported" "run=5.64-long state=started threads=2" "$(pick_up)"
expect "nothing to continue: started" "run cases/paper-bed/jet-5.64-long.toml --threads 2 --quiet" "$(cat "$root/arguments")"

if [ "$failures" -gt 0 ]; then echo "paper-bed runs: $failures check(s) failed"; exit 1; fi
echo "paper-bed runs: all checks passed"
