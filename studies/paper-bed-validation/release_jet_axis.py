"""Does an erupting bubble release its gas toward the jet's axis? A test of the explanation that
docs/validation.md gives for the apex-biased and flank releases of the reference bed: the
continuous jet keeps a column of orifice gas running through each bubble, and the bubble's gas leaves
where that column meets the dome.

For each eruption of an eruption table (a run's from-snapshots/eruptions.csv or a pooled one), the jet
axis in the dome's normalised coordinate (docs/eruption-patterns.md)
    xi_jet = (x_jet - x_apex) / w,
against the release asymmetry A = (Q_left - Q_right) / Q_tot, which is negative when the release
leans to xi > 0. The explanation predicts that the release leans toward the axis: A * xi_jet < 0.
Counted over the eruptions whose apex sits off the axis by more than the orifice's half-width
(|x_apex - x_jet| > d_or / 2; nearer, the column runs up through the apex itself and A says nothing
about it), with the two-sided sign-test probability of at least that many agreements (or
disagreements) if the lean were independent of the axis (a fair coin per eruption), and the Pearson
correlation of -A with xi_jet. Per class, the mean |x_apex - x_jet|.

Writes OUT.csv (eruption, t_e, class, apex offset x_apex - x_jet, xi_jet, A, off_axis, toward_axis)
and prints key=value lines. Bad input (missing file or column) exits with 2 and names it.
Usage: release_jet_axis.py ERUPTIONS_CSV X_JET_M ORIFICE_WIDTH_M OUT.csv
       release_jet_axis.py --self-test"""
import math
import os
import sys
import tempfile

from freeboard_analysis.output import save_text
from freeboard_analysis.errors import InputError
from freeboard_analysis.eruption_table import number, read_eruption_table

COLUMNS = ("eruption", "eruption_time_s", "apex_x_m", "half_width_m", "A", "class")


def sign_test_probability(agreements, n):
    """Two-sided binomial probability of a split at least as uneven as agreements of n, p = 1/2."""
    extreme = max(agreements, n - agreements)
    tail = sum(math.comb(n, k) for k in range(extreme, n + 1)) / 2.0 ** n
    return min(1.0, 2.0 * tail)


def pearson(xs, ys):
    n = len(xs)
    if n < 2:
        return math.nan
    mean_x, mean_y = sum(xs) / n, sum(ys) / n
    covariance = sum((x - mean_x) * (y - mean_y) for x, y in zip(xs, ys))
    spread = math.sqrt(sum((x - mean_x) ** 2 for x in xs) * sum((y - mean_y) ** 2 for y in ys))
    return covariance / spread if spread > 0 else math.nan


def jet_axis_rows(eruptions, jet_x, orifice_width, path):
    """Per eruption with a finite A: its offset from the axis, xi_jet, and whether it leans toward it."""
    rows = []
    for eruption in eruptions:
        asymmetry = number(eruption, "A", path)
        if not math.isfinite(asymmetry):
            continue
        offset = number(eruption, "apex_x_m", path) - jet_x
        xi_jet = -offset / number(eruption, "half_width_m", path)
        off_axis = abs(offset) > orifice_width / 2
        rows.append({"eruption": eruption["eruption"], "table": eruption.get("table", ""),
                     "eruption_time_s": eruption["eruption_time_s"], "class": eruption["class"],
                     "apex_offset_m": offset, "xi_jet": xi_jet, "A": asymmetry,
                     "off_axis": int(off_axis), "toward_axis": int(off_axis and asymmetry * xi_jet < 0)})
    return rows


def summary(rows):
    off_axis = [row for row in rows if row["off_axis"]]
    toward = sum(row["toward_axis"] for row in off_axis)
    values = {"eruptions": len(rows), "off_axis": len(off_axis), "toward_axis": toward,
              "sign_test_p": sign_test_probability(toward, len(off_axis)) if off_axis else math.nan,
              "correlation_minus_A_xi_jet": pearson([row["xi_jet"] for row in rows], [-row["A"] for row in rows])}
    for name in sorted({row["class"] for row in rows}):
        offsets = [abs(row["apex_offset_m"]) for row in rows if row["class"] == name]
        values[f"class_{name}_eruptions"] = len(offsets)
        values[f"class_{name}_mean_abs_apex_offset_m"] = sum(offsets) / len(offsets)
    return values


def csv_text(rows):
    header = "table,eruption,eruption_time_s,class,apex_offset_m,xi_jet,A,off_axis,toward_axis"
    lines = [header] + [f"{row['table']},{row['eruption']},{row['eruption_time_s']},{row['class']},"
                        f"{row['apex_offset_m']:.6g},{row['xi_jet']:.6g},{row['A']:.6g},{row['off_axis']},"
                        f"{row['toward_axis']}" for row in rows]
    return "\n".join(lines) + "\n"


def self_test():
    """Four eruptions about an axis at 0.1 m: two left of it leaning right (toward), one right of it
    leaning left (toward), one right of it leaning right (away), and one on the axis, which counts for
    the correlation but not for the sign test; one without a release (A = nan), which counts nowhere."""
    with tempfile.TemporaryDirectory() as directory:
        path = os.path.join(directory, "e.csv")
        with open(path, "w") as file:
            file.write("eruption,eruption_time_s,apex_x_m,half_width_m,A,class\n")
            file.write("0,1.0,0.05,0.05,-0.8,P4\n1,1.2,0.08,0.04,-0.4,P2\n2,1.4,0.12,0.08,0.3,P2\n")
            file.write("3,1.6,0.14,0.08,-0.5,P4\n4,1.8,0.102,0.08,0.1,P2\n5,2.0,0.1,0.08,nan,no-release\n")
        rows = jet_axis_rows(read_eruption_table(path, COLUMNS, require_rows=False), 0.1, 0.01, path)
    values = summary(rows)
    assert values["eruptions"] == 5 and values["off_axis"] == 4 and values["toward_axis"] == 3, values
    # 3 of 4 agreeing: P(>= 3 heads or >= 3 tails of 4) = 2 * 5/16.
    assert abs(values["sign_test_p"] - 10 / 16) < 1e-15, values
    assert abs(rows[0]["xi_jet"] - 1.0) < 1e-12 and abs(rows[2]["xi_jet"] + 0.25) < 1e-12, rows
    assert rows[4]["off_axis"] == 0, rows[4]
    # -A = (0.8, 0.4, -0.3, 0.5, -0.1) against xi_jet = (1, 0.5, -0.25, -0.5, -0.025).
    xs, ys = (1, 0.5, -0.25, -0.5, -0.025), (0.8, 0.4, -0.3, 0.5, -0.1)
    assert abs(values["correlation_minus_A_xi_jet"] - pearson(xs, ys)) < 1e-12, values
    assert abs(values["class_P4_mean_abs_apex_offset_m"] - 0.045) < 1e-12, values
    assert sign_test_probability(10, 10) == 2 / 1024 and sign_test_probability(0, 0) == 1.0
    print("release_jet_axis_self_test=passed")


def main(arguments):
    if arguments == ["--self-test"]:
        self_test()
        return
    if len(arguments) != 4:
        sys.exit(__doc__)
    try:
        jet_x, orifice_width = float(arguments[1]), float(arguments[2])
    except ValueError:
        sys.stderr.write(f"release_jet_axis: X_JET_M '{arguments[1]}' and ORIFICE_WIDTH_M '{arguments[2]}' "
                         "must be numbers [m]\n")
        sys.exit(2)
    if not orifice_width > 0:
        sys.stderr.write(f"release_jet_axis: ORIFICE_WIDTH_M = {arguments[2]}: must be > 0 [m]\n")
        sys.exit(2)
    try:
        rows = jet_axis_rows(read_eruption_table(arguments[0], COLUMNS, require_rows=False), jet_x, orifice_width,
                             arguments[0])
    except InputError as error:
        sys.stderr.write(f"release_jet_axis: {error}\n")
        sys.exit(2)
    save_text(arguments[3], csv_text(rows))
    for key, value in summary(rows).items():
        print(f"{key}={value:.6g}" if isinstance(value, float) else f"{key}={value}")
    print(f"output={arguments[3]}")


if __name__ == "__main__":
    main(sys.argv[1:])
