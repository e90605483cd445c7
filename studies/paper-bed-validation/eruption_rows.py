"""The per-eruption table of docs/validation.md as Markdown, from an eruption table and,
optionally, its eruption-vortex table: a run's from-snapshots/eruptions.csv and eruption_vortices.csv,
or the pooled ones of `freeboard pool eruptions` and `freeboard pool vortices` (which add a first
column `table`). One row per eruption, in the table's order: t_e, d_b, u_b and alpha = u_b/u_i, the
class, the release features R, F_c/F_m/F_s, H, A, F_pre, the apex velocity at peak release with its
source (and whether a nose pocket was found), and the toroidal-vortex answer.

An eruption's vortex row is the one with the same t_e in the same table: t_e alone names an eruption
within a run, but pooled tables may come from independent realizations of one case, whose clocks step
alike, so two of them can erupt at the same frame. The pooled tables must therefore be numbered alike:
`freeboard pool` numbers its tables in the order given, so the two pools must be given the samples in
one order (validation-outputs.sh --progress). An eruption without a vortex row had its vortex
window cut by the frames.
Writes OUT.md and prints output=OUT.md and rows=N.
Usage: eruption_rows.py ERUPTIONS_CSV [ERUPTION_VORTICES_CSV] OUT.md
       eruption_rows.py --self-test"""
import csv
import os
import sys
import tempfile

from freeboard_analysis.output import save_text

HEADER = ("| # | t_e [s] | d_b [m] | u_b [m/s] (alpha) | class | R | F_c / F_m / F_s | H | A | F_pre "
          "| apex velocity at peak release [m/s] | toroidal pair |\n"
          "|---|---|---|---|---|---|---|---|---|---|---|---|")


def read_rows(path):
    with open(path, newline="") as file:
        return list(csv.DictReader(file))


def vortex_answer(row):
    """The toroidal-pair column: yes with the delay, or the first test the best pair failed."""
    if row is None:
        return "window not covered"
    status = row["status"]
    if status == "toroidal-pair":
        return f"yes, {1000 * float(row['delay_s']):.0f} ms after t_e"
    if status == "off-axis":
        return f"no: pair {1000 * abs(float(row['axis_offset_m'])):.0f} mm off axis"
    return {"no-pair-in-window": "no pair in the window",
            "not-level": "no: pair not level",
            "too-short": "no: pair seen too briefly",
            "no-wall-phase": "no: pair never reaches the walls",
            "no-upward-phase": "no: pair does not rise at the walls"}.get(status, f"no: {status}")


def markdown_row(number, eruption, vortices):
    value = lambda key, digits=2: f"{float(eruption[key]):.{digits}f}"
    source = eruption["apex_velocity_source"].replace("surface-rate", "dy_s/dt").replace("-", " ")
    pocket = "; pocket found" if eruption["pocket"] == "1" else ""
    window = "" if eruption["window_complete"] == "1" else " (window not complete)"
    label = f"{number}" if "table" not in eruption else f"{number} (table {eruption['table']})"
    # The classes without a P number are named by their name alone (unclassified-intermediate, no-release).
    name = eruption["class"] if eruption["class"] == eruption["class_name"] else f"{eruption['class']} {eruption['class_name']}"
    return (f"| {label} | {value('eruption_time_s', 3)} | {value('bubble_diameter_m', 3)} "
            f"| {value('rise_velocity_m_per_s')} ({value('alpha')}) "
            f"| {name}{window} | {value('R')} "
            f"| {value('F_c')} / {value('F_m')} / {value('F_s')} | {value('H')} | {value('A')} | {value('F_pre')} "
            f"| {float(eruption['apex_velocity_at_peak_release_m_per_s']):.2g} ({source}{pocket}) "
            f"| {vortex_answer(vortices.get(eruption_key(eruption)))} |")


def eruption_key(row):
    """What names an eruption across pooled tables: its table (absent in a single run's) and its t_e."""
    return row.get("table"), row["eruption_time_s"]


def table_text(eruptions, vortex_rows):
    vortices = {eruption_key(row): row for row in vortex_rows}
    return "\n".join([HEADER] + [markdown_row(k, row, vortices) for k, row in enumerate(eruptions)]) + "\n"


def self_test():
    """Three pooled eruptions: one matched by a pair 40 ms later; one of another table at the same t_e,
    which must take its own table's vortex row, not the first's; one whose vortex window was cut. The
    rows carry their own numbers, the join is by table and t_e, and the cut one says so."""
    columns = ("table,eruption,eruption_time_s,bubble_diameter_m,rise_velocity_m_per_s,alpha,class,class_name,R,"
               "F_c,F_m,F_s,H,A,F_pre,apex_velocity_at_peak_release_m_per_s,pocket,apex_velocity_source,"
               "window_complete")
    with tempfile.TemporaryDirectory() as directory:
        eruptions, vortices = os.path.join(directory, "e.csv"), os.path.join(directory, "v.csv")
        with open(eruptions, "w") as file:
            file.write(columns + "\n")
            file.write("0,3,1.2699999999998766,0.0567,0.41,0.22,P2,apex-biased,0.2,0.7,0.25,0.05,0.8,0.1,0.2,"
                       "-0.5,0,dome-particles,1\n")
            file.write("1,0,2.5,0.06,0.5,0.27,P4,flank,0.5,0.3,0.3,0.4,0.8,-0.9,0.1,-0.7,1,surface-particles,1\n")
            file.write("1,1,1.2699999999998766,0.05,0.4,0.21,P2,apex-biased,0.3,0.6,0.3,0.1,0.8,0.0,0.2,"
                       "-0.6,0,dome-particles,1\n")
        with open(vortices, "w") as file:
            file.write("table,eruption,eruption_time_s,delay_s,axis_offset_m,status\n")
            file.write("0,3,1.2699999999998766,0.04,0.002,toroidal-pair\n")
            file.write("1,1,1.2699999999998766,nan,0.03,off-axis\n")
        text = table_text(read_rows(eruptions), read_rows(vortices))
    lines = text.splitlines()
    assert len(lines) == 5, lines
    assert lines[2].startswith("| 0 (table 0) | 1.270 | 0.057 | 0.41 (0.22) | P2 apex-biased | 0.20 "), lines[2]
    assert lines[2].endswith("| -0.5 (dome particles) | yes, 40 ms after t_e |"), lines[2]
    assert "(surface particles; pocket found)" in lines[3], lines[3]
    assert lines[3].endswith("| window not covered |"), lines[3]
    assert lines[4].startswith("| 2 (table 1) | 1.270 |"), lines[4]
    assert lines[4].endswith("| no: pair 30 mm off axis |"), lines[4]
    print("eruption_rows_self_test=passed")


def main(arguments):
    if arguments == ["--self-test"]:
        self_test()
        return
    if len(arguments) not in (2, 3):
        sys.exit(__doc__)
    eruptions = read_rows(arguments[0])
    vortex_rows = read_rows(arguments[1]) if len(arguments) == 3 else []
    save_text(arguments[-1], table_text(eruptions, vortex_rows))
    print(f"rows={len(eruptions)}\noutput={arguments[-1]}")


if __name__ == "__main__":
    main(sys.argv[1:])
