#!/usr/bin/env bash
# The command-line contract of `freeboard` (README): exit codes, messages naming the key, the help of
# every command, nothing written on bad input, and the outputs of a short run.
set -euo pipefail
freeboard="$1"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
fail() { echo "FAILED: $*" >&2; exit 1; }

"$freeboard" --version | grep -q "freeboard" || fail "--version"
"$freeboard" defaults > "$work/defaults.toml"
"$freeboard" check "$work/defaults.toml" > /dev/null || fail "the defaults template does not validate"

# The help of every command and subcommand exits with 0 and names its options (and its commands);
# 'freeboard' alone is 'freeboard --help'. To a file: grep -q on a pipe could close it early (SIGPIPE).
"$freeboard" > "$work/bare.txt" || fail "freeboard without a command: exit code $?"
"$freeboard" --help > "$work/help.txt" || fail "--help: exit code $?"
cmp -s "$work/bare.txt" "$work/help.txt" || fail "freeboard without a command does not print the help"
while IFS='|' read -r command words; do
  # shellcheck disable=SC2086
  "$freeboard" $command --help > "$work/help.txt" || fail "$command --help: exit code $?"
  grep -q "^Usage: freeboard $command" "$work/help.txt" || fail "$command --help: no usage line"
  for word in $words; do
    grep -q -- "$word" "$work/help.txt" || fail "'$command --help' does not mention $word"
  done
done <<'COMMANDS'
|run check defaults analyse pool checkpoint bench --version exit
run|CASE.toml --out --resume --threads --max-steps --quiet -q --take-over
check|CASE.toml --bed-comes-later
defaults|
analyse|DIR --threshold --averages-from --quiet eruptions vortices
analyse eruptions|DIR --void-threshold --tracer-threshold --interstitial-velocity --tracer --out --quiet
analyse vortices|DIR --void-threshold --gamma-radius --min-core-cells --eruptions --out --quiet
pool|eruptions vortices
pool eruptions|OUT TABLE --from --interstitial-velocity
pool vortices|OUT TABLE --from
checkpoint|compact
checkpoint compact|DIR OUT.h5
bench|dem flow coupled
bench dem|--particles --steps --threads --bed --quiet
bench flow|--steps --linear-solver --coupling --velocity-relaxation --pressure-relaxation --freeze-pressure-matrix --log
bench coupled|--case --bed --steps --threads --quiet
COMMANDS

# A refused command line exits with 2 and names what it refused: an unknown command, an option of
# another command (each command knows its own only), a value out of its range (named with the option),
# and --out with --resume. Nothing runs, so nothing is written.
refused() {
  local what="$1"
  shift
  set +e
  "$freeboard" "$@" > /dev/null 2> "$work/stderr-refused.txt"
  local code=$?
  set -e
  [ "$code" -eq 2 ] || fail "$*: exit code $code, expected 2"
  grep -q "^error: " "$work/stderr-refused.txt" || fail "$*: no error line"
  for fragment in $what; do
    grep -q -- "$fragment" "$work/stderr-refused.txt" || fail "$*: the message does not name $fragment"
  done
}
refused "frobnicate" frobnicate
refused "'expand' compact" checkpoint expand "$work" "$work/x.h5"
refused "eruptions vortices" pool
refused "--eruptions" analyse "$work" --eruptions "$work/defaults.toml"
refused "--interstitial-velocity" pool vortices "$work/pooled" "$work/defaults.toml" --interstitial-velocity 1
refused "--threshold" analyse vortices "$work" --threshold 0.5
refused "--threads" bench flow --threads 2
refused "--threads" check "$work/defaults.toml" --threads 2
refused "--quiet" pool eruptions "$work/pooled" "$work/defaults.toml" --quiet
refused "--threads 0 1024" run "$work/defaults.toml" --threads 0
refused "--max-steps 0" run "$work/defaults.toml" --max-steps 0
refused "--out --resume" run "$work/defaults.toml" --out "$work/out" --resume "$work"
refused "--particles 0" bench dem --particles 0
refused "--steps 2.5" bench dem --steps 2.5
refused "--velocity-relaxation 1.5 (0, 1]" bench flow --velocity-relaxation 1.5
refused "--linear-solver magic iterative" bench flow --linear-solver magic
refused "--case --bed" bench coupled --case "$work/defaults.toml" --bed "$work/defaults.toml"
refused "--averages-from -1" analyse "$work" --averages-from -1
refused "--threshold inf" analyse "$work" --threshold inf
refused "--from -0.5" pool eruptions "$work/pooled" "$work/defaults.toml" --from -0.5
refused "--tracer-threshold 0 (0, 1]" analyse eruptions "$work" --tracer-threshold 0
refused "--min-core-cells 0" analyse vortices "$work" --min-core-cells 0
refused "no-such-case.toml" check "$work/no-such-case.toml"
[ ! -e "$work/out" ] && [ ! -e "$work/pooled" ] || fail "a refused command line wrote its output folder"

cat > "$work/bad.toml" <<'TOML'
[contact]
restitutoin = 0.9
friction = -1.0
[output]
directory = "should-not-exist"
TOML
set +e
"$freeboard" run "$work/bad.toml" --out "$work/out" 2> "$work/stderr.txt"
code=$?
set -e
[ "$code" -eq 2 ] || fail "bad case exit code $code, expected 2"
grep -q "restitutoin" "$work/stderr.txt" || fail "message does not name the unknown key"
grep -q "restitution" "$work/stderr.txt" || fail "no did-you-mean suggestion"
grep -q "friction" "$work/stderr.txt" || fail "message does not name the out-of-range key"

# A bed stated in a CSV file: check reads it row by row; a bad row is bad input (exit 2) named by file,
# line, column and value, and a good file passes.
printf 'x, y, z, diameter, vy, frozen\n0.015, 0.015, 0.0048, 1.2e-3, -0.5, 0\n0.015, 0.011, 0.0048, 4e-3, 0, 1\n' \
  > "$work/bed.csv"
cat > "$work/listed.toml" <<TOML
[run]
model = "dem"
end_time = 0.0005
[domain]
size = [0.03, 0.03, 0.0096]
[particles]
file = "$work/bed.csv"
TOML
"$freeboard" check "$work/listed.toml" > /dev/null || fail "a case with a good particle file does not validate"
sed 's/4e-3, 0, 1/-4e-3, 0, 1/' "$work/bed.csv" > "$work/bad_bed.csv"
sed "s|bed.csv|bad_bed.csv|" "$work/listed.toml" > "$work/bad_listed.toml"
set +e
"$freeboard" check "$work/bad_listed.toml" > /dev/null 2> "$work/stderr-bed.txt"
code=$?
set -e
[ "$code" -eq 2 ] || fail "bad particle file: exit code $code, expected 2"
grep -q "bad_bed.csv:3: diameter = -0.004" "$work/stderr-bed.txt" || fail "bad particle file: the message does not name line and value"
[ ! -e "$work/out" ] || fail "output written for a bad case"

set +e
"$freeboard" run "$work/defaults.toml" --threads zero 2> "$work/stderr.txt"
code=$?
set -e
[ "$code" -eq 2 ] || fail "bad --threads exit code $code"
grep -q -- "--threads" "$work/stderr.txt" || fail "message does not name --threads"

cat > "$work/short.toml" <<'TOML'
[run]
end_time = 0.0005
[domain]
size = [0.03, 0.03, 0.0096]
[flow]
cells = [9, 8, 1]
[particles]
count = 500
[output]
snapshot_interval = 0.00025
[[tracer]]
name = "marker"
initial_mass_fraction = 0.5
TOML
"$freeboard" run "$work/short.toml" --out "$work/run" --threads 2 --quiet > "$work/run.txt"
grep -q "status=finished" "$work/run.txt" || fail "short run did not finish"
for file in particles_000000.h5 particles_000001.h5 particles_000002.h5 particles.xmf final.h5 checkpoint.h5 flow_steps.csv; do
  [ -s "$work/run/$file" ] || fail "missing output $file"
done
ls "$work/run" | grep -q '\.tmp' && fail "temporary file left behind"

# Diagnostics again from the snapshots; a directory without snapshots is bad input.
"$freeboard" analyse "$work/run" --quiet > "$work/analyse.txt" || fail "analyse failed"
grep -q "snapshots=3" "$work/analyse.txt" || fail "analyse did not read the three snapshots"
[ -s "$work/run/from-snapshots/bed_surface.csv" ] || fail "analyse wrote no bed_surface.csv"
set +e
"$freeboard" analyse "$work/nothing-here" 2> "$work/stderr.txt"
code=$?
"$freeboard" analyse "$work/run" --threshold 1.5 2> "$work/stderr-threshold.txt"
code_threshold=$?
set -e
[ "$code" -eq 2 ] || fail "analyse without snapshots: exit code $code, expected 2"
grep -q "nothing-here" "$work/stderr.txt" || fail "analyse: the message does not name the directory"
[ "$code_threshold" -eq 2 ] || fail "analyse --threshold 1.5: exit code $code_threshold, expected 2"
grep -q -- "--threshold" "$work/stderr-threshold.txt" || fail "analyse: the message does not name --threshold"

# Vortices from the same snapshots (`analyse vortices DIR`); bad options and a missing directory are bad
# input, named in the message.
"$freeboard" analyse vortices "$work/run" --quiet > "$work/vortices.txt" || fail "analyse vortices failed"
grep -q "snapshots=3" "$work/vortices.txt" || fail "analyse vortices did not read the three snapshots"
grep -q "void_threshold=0.95" "$work/vortices.txt" || fail "analyse vortices: no default void threshold"
for file in vortex_cores.csv vortex_tracks.csv vortex_pairs.csv vortices.h5; do
  [ -s "$work/run/from-snapshots/$file" ] || fail "analyse vortices wrote no $file"
done
head -1 "$work/run/from-snapshots/vortex_cores.csv" | grep -q "^time_s,track,sense," || fail "vortex_cores.csv header"
ls "$work/run/from-snapshots" | grep -q '\.tmp' && fail "analyse vortices left a temporary file"
set +e
"$freeboard" analyse vortices "$work/nothing-here" 2> "$work/stderr.txt"
code=$?
"$freeboard" analyse vortices "$work/run" --void-threshold 1.5 2> "$work/stderr-void.txt"
code_void=$?
"$freeboard" analyse vortices "$work/run" --gamma-radius 0 2> "$work/stderr-radius.txt"
code_radius=$?
"$freeboard" analyse "$work/run" --min-core-cells 4 2> "$work/stderr-form.txt"
code_form=$?
set -e
[ "$code" -eq 2 ] || fail "analyse vortices without snapshots: exit code $code, expected 2"
grep -q "nothing-here" "$work/stderr.txt" || fail "analyse vortices: the message does not name the directory"
[ "$code_void" -eq 2 ] || fail "analyse vortices --void-threshold 1.5: exit code $code_void, expected 2"
grep -q -- "--void-threshold: Value 1.5 is not a number in (0, 1)" "$work/stderr-void.txt" ||
  fail "analyse vortices: the message does not name --void-threshold, its value and its range"
[ "$code_radius" -eq 2 ] || fail "analyse vortices --gamma-radius 0: exit code $code_radius, expected 2"
grep -q -- "--gamma-radius" "$work/stderr-radius.txt" || fail "analyse vortices: the message does not name --gamma-radius"
[ "$code_form" -eq 2 ] || fail "analyse DIR --min-core-cells: exit code $code_form, expected 2"
grep -q -- "--min-core-cells" "$work/stderr-form.txt" || fail "analyse DIR: the message does not name --min-core-cells"

# Eruptions from the same snapshots (the run wrote no gas frames); bad options are bad input.
"$freeboard" analyse eruptions "$work/run" --quiet > "$work/eruptions.txt" || fail "analyse eruptions failed"
grep -q "source=snapshots" "$work/eruptions.txt" || fail "analyse eruptions did not fall back to the snapshots"
grep -q "tracer=marker" "$work/eruptions.txt" || fail "analyse eruptions did not follow the case's tracer"
for file in eruptions.csv release_classes.csv eruptions.h5; do
  [ -s "$work/run/from-snapshots/$file" ] || fail "analyse eruptions wrote no $file"
done
set +e
"$freeboard" analyse eruptions "$work/run" --void-threshold 1.5 2> "$work/stderr-void.txt"
code_void=$?
"$freeboard" analyse eruptions "$work/run" --tracer acetone 2> "$work/stderr-tracer.txt"
code_tracer=$?
set -e
[ "$code_void" -eq 2 ] || fail "analyse eruptions --void-threshold 1.5: exit code $code_void, expected 2"
grep -q -- "--void-threshold" "$work/stderr-void.txt" || fail "analyse eruptions: the message does not name --void-threshold"
[ "$code_tracer" -eq 2 ] || fail "analyse eruptions --tracer acetone: exit code $code_tracer, expected 2"
grep -q "acetone" "$work/stderr-tracer.txt" || fail "analyse eruptions: the message does not name the tracer"

# The vortex pairs matched to those eruptions (`analyse vortices DIR --eruptions FILE`); a missing table
# is bad input naming it, and 'analyse eruptions' has no --eruptions.
"$freeboard" analyse vortices "$work/run" --eruptions "$work/run/from-snapshots/eruptions.csv" --quiet \
  > "$work/matched.txt" || fail "analyse vortices --eruptions failed"
for key in eruptions eruptions_with_toroidal_pair toroidal_pair_fraction toroidal_pair_lower_95 toroidal_pair_upper_95; do
  grep -q "^$key=" "$work/matched.txt" || fail "analyse vortices --eruptions printed no $key"
done
head -1 "$work/run/from-snapshots/eruption_vortices.csv" | grep -q "^eruption,track,eruption_time_s," \
  || fail "eruption_vortices.csv header"
set +e
"$freeboard" analyse vortices "$work/run" --eruptions "$work/no-such-eruptions.csv" 2> "$work/stderr-table.txt"
code_table=$?
"$freeboard" analyse eruptions "$work/run" --eruptions "$work/run/from-snapshots/eruptions.csv" 2> "$work/stderr-misplaced.txt"
code_misplaced=$?
set -e
[ "$code_table" -eq 2 ] || fail "analyse vortices --eruptions MISSING: exit code $code_table, expected 2"
grep -q "no-such-eruptions.csv" "$work/stderr-table.txt" || fail "analyse vortices: the message does not name the eruption table"
[ "$code_misplaced" -eq 2 ] || fail "analyse eruptions --eruptions: exit code $code_misplaced, expected 2"
grep -q -- "--eruptions" "$work/stderr-misplaced.txt" || fail "analyse eruptions: the message does not name --eruptions"

# --out sends one threshold setting of a scan to its own directory, the same tables; 'analyse DIR'
# has no --out (it always writes DIR/from-snapshots/).
"$freeboard" analyse eruptions "$work/run" --void-threshold 0.7 --out "$work/scan-0.7" --quiet > "$work/scan.txt" \
  || fail "analyse eruptions --out failed"
grep -q "^output=$work/scan-0.7$" "$work/scan.txt" || fail "analyse eruptions --out: output= does not name the directory"
grep -q "^void_threshold=0.7$" "$work/scan.txt" || fail "analyse eruptions --out: the threshold did not apply"
[ -s "$work/scan-0.7/eruptions.csv" ] || fail "analyse eruptions --out wrote no eruptions.csv there"
"$freeboard" analyse vortices "$work/run" --eruptions "$work/scan-0.7/eruptions.csv" --out "$work/scan-0.7" --quiet \
  > /dev/null || fail "analyse vortices --out failed"
[ -s "$work/scan-0.7/eruption_vortices.csv" ] || fail "analyse vortices --out wrote no eruption_vortices.csv there"
set +e
"$freeboard" analyse "$work/run" --out "$work/elsewhere" 2> "$work/stderr-out.txt"
code_out=$?
set -e
[ "$code_out" -eq 2 ] || fail "analyse DIR --out: exit code $code_out, expected 2"
grep -q -- "--out" "$work/stderr-out.txt" || fail "analyse DIR --out: the message does not name --out"
[ ! -e "$work/elsewhere" ] || fail "analyse DIR --out wrote $work/elsewhere"

# A later case starts from the saved bed of the first one.
cat > "$work/resume_bed.toml" <<TOML
[run]
model = "dem"
end_time = 0.00025
[domain]
size = [0.03, 0.03, 0.0096]
[particles]
count = 500
initial_bed = "$work/run/final.h5"
[output]
snapshot_interval = 0.0
TOML
"$freeboard" run "$work/resume_bed.toml" --out "$work/from_bed" -q > "$work/from_bed.txt"   # -q: --quiet
grep -q "particles=500" "$work/from_bed.txt" || fail "run from a saved bed lost particles"
# check reads the saved bed: a missing one, or one wider than the domain, is refused naming the keys,
# unless --bed-comes-later (a chain whose earlier case writes it).
sed "s|run/final.h5|no-such-bed.h5|" "$work/resume_bed.toml" > "$work/missing_bed.toml"
refused "particles.initial_bed no-such-bed.h5 such" check "$work/missing_bed.toml"
"$freeboard" check --bed-comes-later "$work/missing_bed.toml" > /dev/null || fail "check --bed-comes-later"
sed "s|size = \[0.03, 0.03, 0.0096\]|size = [0.02, 0.03, 0.0096]|" "$work/resume_bed.toml" > "$work/narrow_bed.toml"
refused "particles.initial_bed outside domain.size along" check "$work/narrow_bed.toml"
refused "particles.initial_bed domain.size" run "$work/narrow_bed.toml" --out "$work/narrow"
[ ! -e "$work/narrow" ] || fail "a refused saved bed left an output folder"
printf '[output]\ndirectory = ""\n' > "$work/no_directory.toml"
refused "\[output\] directory folder" check "$work/no_directory.toml"
grep -q "status=finished" "$work/from_bed.txt" || fail "run from a saved bed did not finish"
# SIGTERM: the run finishes its step, writes final.h5 and checkpoint.h5, exits with 130; --resume
# then continues it to the end, and a case that differs in more than end_time is refused.
sed 's/end_time = 0.0005/end_time = 5.0/' "$work/short.toml" > "$work/long.toml"
"$freeboard" run "$work/long.toml" --out "$work/long" --threads 1 --quiet > "$work/long.txt" &
pid=$!
for attempt in $(seq 1 100); do [ -s "$work/long/particles_000001.h5" ] && break; sleep 0.1; done
kill -TERM "$pid"
set +e
wait "$pid"
code=$?
set -e
[ "$code" -eq 130 ] || fail "SIGTERM exit code $code, expected 130"
grep -q "status=stopped" "$work/long.txt" || fail "stopped run did not say so"
[ -s "$work/long/checkpoint.h5" ] || fail "no checkpoint after SIGTERM"
ls "$work/long" | grep -q '\.tmp' && fail "temporary file left behind after SIGTERM"
stopped_at=$(sed -n 's/^simulated_time_s=//p' "$work/long.txt")
end_time=$(awk -v t="$stopped_at" 'BEGIN { printf "%.4f", t + 0.001 }')
sed "s/end_time = 5.0/end_time = $end_time/" "$work/long.toml" > "$work/shorter.toml"
"$freeboard" run "$work/shorter.toml" --resume "$work/long" --quiet > "$work/resumed.txt"
grep -q "status=finished" "$work/resumed.txt" || fail "resumed run did not finish"
resumed_to=$(sed -n 's/^simulated_time_s=//p' "$work/resumed.txt")
awk -v a="$resumed_to" -v b="$end_time" 'BEGIN { exit !(a - b < 1e-9 && b - a < 1e-9) }' ||
  fail "resumed run ended at $resumed_to s, not at the new end time $end_time s"
sed 's/count = 500/count = 400/' "$work/shorter.toml" > "$work/other.toml"
set +e
"$freeboard" run "$work/other.toml" --resume "$work/long" 2> "$work/stderr.txt" > /dev/null
code=$?
set -e
[ "$code" -eq 2 ] || fail "resume with another case: exit code $code, expected 2"
grep -q "differs from the case of checkpoint" "$work/stderr.txt" || fail "resume with another case: no clear message"
grep -q "\[particles\] count: 500 in the checkpoint, 400 in" "$work/stderr.txt" ||
  fail "resume with another case: the message does not name the changed key with both values"
set +e
"$freeboard" run --resume "$work/nothing-here" 2> "$work/stderr.txt" > /dev/null
code=$?
set -e
[ "$code" -eq 2 ] || fail "resume without a checkpoint: exit code $code, expected 2"
# checkpoint compact: the run's checkpoint in compact form, which a run in another folder resumes from
# to the same end; a folder without a checkpoint, or a wrong form, is bad input with nothing written.
"$freeboard" checkpoint compact "$work/long" "$work/compact.h5" > "$work/compact.txt" || fail "checkpoint compact failed"
grep -q "^compact_bytes=" "$work/compact.txt" || fail "checkpoint compact: no compact_bytes= line"
mkdir "$work/carried" && cp "$work/compact.h5" "$work/carried/checkpoint.h5"
"$freeboard" run "$work/shorter.toml" --resume "$work/carried" --quiet > "$work/carried.txt" 2> "$work/stderr.txt" ||
  fail "resume from a compact checkpoint failed"
grep -q "compact checkpoint" "$work/stderr.txt" || fail "resume from a compact checkpoint: no note that it is not bit for bit"
carried_to=$(sed -n 's/^simulated_time_s=//p' "$work/carried.txt")
[ "$carried_to" = "$resumed_to" ] || fail "carried run ended at $carried_to s, the resumed one at $resumed_to s"
for form in "compact $work/nothing-here $work/x.h5" "compact $work/long" "expand $work/long $work/x.h5"; do
  set +e
  # shellcheck disable=SC2086
  "$freeboard" checkpoint $form 2> "$work/stderr.txt" > /dev/null
  code=$?
  set -e
  [ "$code" -eq 2 ] || fail "checkpoint $form: exit code $code, expected 2"
  [ ! -e "$work/x.h5" ] || fail "checkpoint $form: wrote a file"
done
grep -q "'freeboard checkpoint' has no command 'expand'; it has compact" "$work/stderr.txt" ||
  fail "checkpoint with a wrong form: the message does not name the commands there are"
# pool eruptions or vortices without a table, an unknown kind, a velocity for vortices, or --from
# given to another command: bad input.
for form in "pool eruptions $work/pooled" "pool vortices $work/pooled" "pool $work/pooled $work/table.csv" \
  "pool bubbles $work/pooled $work/table.csv" "pool vortices $work/pooled $work/table.csv --interstitial-velocity 1" \
  "run --from 1.0 $work/short.toml"; do
  set +e
  # shellcheck disable=SC2086
  "$freeboard" $form 2> /dev/null > /dev/null
  code=$?
  set -e
  [ "$code" -eq 2 ] || fail "$form: exit code $code, expected 2"
done
[ ! -e "$work/pooled" ] || fail "pool with a wrong form wrote its output folder"
# A failing health check (here the Courant limit, crossed as the jet ramps up) stops the run with
# exit code 1 and a message naming the limit, and keeps the last good checkpoint.
cat > "$work/failing.toml" <<'TOML'
[run]
end_time = 0.01
[domain]
size = [0.03, 0.03, 0.0096]
[flow]
cells = [9, 8, 1]
cfl_limit = 0.2
[particles]
count = 200
[output]
snapshot_interval = 0.0
checkpoint_interval = 0.0005
[[boundary]]
side = "y-low"
kind = "inflow"
  [[boundary.segment]]
  from = [0.0, 0.0, 0.0]
  to = [0.03, 0.0, 0.0096]
  superficial_velocity = 0.665
  [[boundary.segment]]
  from = [0.01, 0.0, 0.0]
  to = [0.02, 0.0, 0.0096]
  superficial_velocity = 50.0
  ramp_time = 0.005
TOML
set +e
"$freeboard" run "$work/failing.toml" --out "$work/failing" --threads 1 --quiet > /dev/null 2> "$work/stderr.txt"
code=$?
set -e
[ "$code" -eq 1 ] || fail "failing run: exit code $code, expected 1"
grep -qi "courant" "$work/stderr.txt" || fail "failing run: the message does not name the Courant limit"
grep -q "the last good checkpoint is kept" "$work/stderr.txt" || fail "failing run: no word of the last checkpoint"
[ -s "$work/failing/checkpoint.h5" ] || fail "failing run: the last good checkpoint is gone"
ls "$work/failing" | grep -q '\.tmp' && fail "failing run: temporary file left behind"
echo "command-line contract: all checks passed"
