"""The sensitivity of the release classes to the two free thresholds of the eruption rule (
shared/reference/eruptions-vortices-validation.md 1.5: scan eps_b over 0.7-0.85; c_th is free because
Hartung's PLIF threshold is unknown).

For every pair (eps_b, c_th) of the grid it runs
  freeboard analyse eruptions RUN_DIR --void-threshold eps_b --tracer-threshold c_th --out OUT/eps_b-c_th
and collects its key=value lines: the number of eruptions, the count of each class with its Wilson
95 % interval, and the mean bubble regime alpha = u_b/u_i. Writes OUT/threshold_scan.csv, one row per
pair (the per-eruption tables stay in the pair's directory), and prints the same rows as key=value
lines. The class names are the binary's own, so a new class needs no change here.

With --pool, the scan of a run carried across machines: each segment's scan left its pairs' tables
as DIR/eps_b-c_th-eruptions.csv (validation-outputs.sh --progress), and every pair is
  freeboard pool eruptions OUT/eps_b-c_th DIR1/eps_b-c_th-eruptions.csv DIR2/... --from T
instead: the complete windows after T of all segments as one sample.
Usage: eruption_threshold_scan.py FREEBOARD RUN_DIR OUT U_I [--void-thresholds 0.7,0.8,0.85]
                                  [--tracer-thresholds 0.1,0.2,0.3]
       eruption_threshold_scan.py FREEBOARD --pool DIR[,DIR...] OUT U_I --from T [the same options]"""
import os
import subprocess
import sys

from freeboard_analysis.output import save_text


def parse_key_values(text):
    """The key=value lines of a Freeboard command, as a dict of strings."""
    values = {}
    for line in text.splitlines():
        key, separator, value = line.partition("=")
        if separator:
            values[key.strip()] = value.strip()
    return values


def class_names(values):
    """The classes the command reported, in its order: keys class_NAME that have a _fraction partner."""
    return [key[len("class_"):] for key in values
            if key.startswith("class_") and key + "_fraction" in values]


def scan_row(values, void_threshold, tracer_threshold):
    """One row of the scan: the thresholds, the eruption count, alpha, then count/lower/upper per class."""
    row = {"void_threshold": void_threshold, "tracer_threshold": tracer_threshold,
           "eruptions": values["eruptions"], "mean_alpha": values["mean_alpha"]}
    for name in class_names(values):
        for suffix, column in (("", ""), ("_lower_95", "_lower_95"), ("_upper_95", "_upper_95")):
            row[name + column] = values["class_" + name + suffix]
    return row


def parse_list(text, option):
    try:
        numbers = [float(item) for item in text.split(",")]
    except ValueError:
        sys.exit(f"eruption_threshold_scan: {option} = '{text}': must be comma-separated numbers")
    return numbers


def main(arguments):
    # The pooling form names segment folders where the other names a run folder.
    pool_directories = None
    if len(arguments) >= 3 and arguments[1] == "--pool":
        pool_directories = arguments[2].split(",")
        arguments = arguments[:1] + ["(pooled)"] + arguments[3:]
    if len(arguments) < 4:
        sys.exit(__doc__)
    freeboard, run_directory, out, interstitial_velocity = arguments[:4]
    rest = arguments[4:]
    void_thresholds, tracer_thresholds, from_time = [0.7, 0.8, 0.85], [0.1, 0.2, 0.3], None
    while rest:
        if len(rest) < 2 or rest[0] not in ("--void-thresholds", "--tracer-thresholds", "--from"):
            sys.exit(f"eruption_threshold_scan: unknown option '{rest[0]}'\n{__doc__}")
        numbers = parse_list(rest[1], rest[0])
        if rest[0] == "--void-thresholds":
            void_thresholds = numbers
        elif rest[0] == "--tracer-thresholds":
            tracer_thresholds = numbers
        else:
            from_time = numbers[0]
        rest = rest[2:]
    if (from_time is None) != (pool_directories is None):
        sys.exit(f"eruption_threshold_scan: --from goes with --pool, and only with it\n{__doc__}")
    os.makedirs(out, exist_ok=True)
    rows = []
    for void_threshold in void_thresholds:
        for tracer_threshold in tracer_thresholds:
            pair = f"{void_threshold:g}-{tracer_threshold:g}"
            directory = os.path.join(out, pair)
            if pool_directories is None:
                command = [freeboard, "analyse", "eruptions", run_directory, "--void-threshold", f"{void_threshold:g}",
                           "--tracer-threshold", f"{tracer_threshold:g}", "--interstitial-velocity",
                           interstitial_velocity, "--out", directory, "--quiet"]
            else:
                command = ([freeboard, "pool", "eruptions", directory] +
                           [os.path.join(segment, f"{pair}-eruptions.csv") for segment in pool_directories] +
                           ["--from", f"{from_time:g}", "--interstitial-velocity", interstitial_velocity])
            result = subprocess.run(command, capture_output=True, text=True)
            if result.returncode != 0:
                sys.exit(f"eruption_threshold_scan: {' '.join(command)} failed ({result.returncode}):\n{result.stderr}")
            rows.append(scan_row(parse_key_values(result.stdout), void_threshold, tracer_threshold))
    columns = list(rows[0].keys())
    lines = [",".join(columns)] + [",".join(str(row[column]) for column in columns) for row in rows]
    save_text(os.path.join(out, "threshold_scan.csv"), "\n".join(lines) + "\n")
    for index, row in enumerate(rows):
        for column in columns:
            print(f"scan_{index}_{column}={row[column]}")
    print(f"output={os.path.join(out, 'threshold_scan.csv')}")


if __name__ == "__main__":
    main(sys.argv[1:])
