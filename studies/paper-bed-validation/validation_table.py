"""The numbers behind docs/validation.md: for each run, what Freeboard gives for each statement of the
reference paper about its time-averaged gas velocity, bed surface and bubbles.

From RUN_DIR/averages.h5 (time-averaged interstitial gas velocity), bed_surface.csv and bubbles.csv:
- in_bed_centre_is_highest: <u_y>(x) at half the mean bed height peaks within one cell of the centre;
- freeboard profile at the surface + 0.05, 0.10, 0.15 and 0.20 m: the centre value (mean of the three
  central columns) against the near-wall peak (largest <u_y> within 30 mm of either wall), and whether
  the difference shrinks with height;
- toward_walls_fraction: the share of columns whose <u_x> one to two cells above the mean surface
  points toward the nearer wall;
- centre and wall values at y = 0.28 m (the paper's Fig. 5b height);
- the mean bed surface height over the averaging window (the paper: near 0.23 m at 5.64 m/s);
- bubble tracks (at least 4 frames) born at the orifice in the window: the median rise velocity
  against the interstitial U_mf, and the number of eruptions in the window: from the table of
  `freeboard analyse eruptions` (RUN_DIR/from-snapshots/eruptions.csv) when it exists
  (eruptions_from_analysis_table = 1), else the orifice tracks whose last frame reaches within three
  cells of the mean surface (they end by opening to the freeboard).
And across the runs, labelled by their jet velocity, the paper's Fig. 5b statement: for each pair of
consecutive velocities the change of the centre and of the wall value at y = 0.28 m (run "trend",
quantities A_to_B.centre_change_m_per_s and A_to_B.wall_change_m_per_s), and with three or more runs
whether the first step matches the paper (centre falls and walls rise: first_step_as_paper = 1) and
whether the next step turns both changes round (trend_reverses = 1).
Writes OUT.csv (run, quantity, value) and prints the same as key=value lines.
Usage: validation_table.py OUT_PREFIX INTERSTITIAL_UMF LABEL=RUN_DIR[=AVERAGES_H5] ...
       (AVERAGES_H5 defaults to RUN_DIR/averages.h5; its sampled window is the window of every number)
       validation_table.py --self-test   (the trend rows on made-up profiles)"""
import os
import sys

import numpy as np

from freeboard_analysis.output import save_text
from freeboard_analysis.bubble_statistics import BIRTH_HEIGHT, MIN_FRAMES, frame_window
from freeboard_analysis.freeboard_h5 import read_averages

WALL_BAND = 0.03       # [m] "near the walls"
ERUPTION_CELLS = 3     # a track ending this many cells below the surface or closer erupted


def read_csv(path):
    return np.atleast_1d(np.genfromtxt(path, delimiter=",", names=True))


def row_profile(field, y, height):
    """field[row](x) at `height`, linear between the cell centres around it."""
    row = int(np.clip(np.searchsorted(y, height) - 1, 0, len(y) - 2))
    weight = np.clip((height - y[row]) / (y[row + 1] - y[row]), 0.0, 1.0)
    return (1.0 - weight) * field[row] + weight * field[row + 1]


def centre_and_walls(profile, x, width):
    middle = np.argsort(np.abs(x - 0.5 * width))[:3]
    near_wall = (x < WALL_BAND) | (x > width - WALL_BAND)
    return float(profile[middle].mean()), float(profile[near_wall].max())


def run_numbers(run_dir, averages_path, interstitial_minimum):
    averages = read_averages(averages_path)
    x, y = averages["x"], averages["y"]
    spacing_y = float(averages["spacing"][1])
    width = float(averages["cells"][0] * averages["spacing"][0])
    vertical = averages["interstitial_velocity"][0][..., 1]
    horizontal = averages["interstitial_velocity"][0][..., 0]
    start, end = averages["first_sample_time"], averages["last_sample_time"]
    numbers = {"averaging_from_s": start, "averaging_to_s": end, "averaged_s": averages["sampled_time"]}

    surface = read_csv(os.path.join(run_dir, "bed_surface.csv"))
    low, high = frame_window(surface["time_s"], start, end)
    window = (surface["time_s"] >= low) & (surface["time_s"] <= high)
    bed_height = float(surface["mean_height_m"][window].mean())
    numbers["mean_bed_height_m"] = bed_height
    numbers["bed_height_std_m"] = float(surface["mean_height_m"][window].std())

    in_bed = row_profile(vertical, y, 0.5 * bed_height)
    numbers["in_bed_peak_x_m"] = float(x[np.argmax(in_bed)])
    # The neighbour column of the centre lies exactly one cell away, to round-off: hence the 1e-9.
    numbers["in_bed_centre_is_highest"] = int(abs(x[np.argmax(in_bed)] - 0.5 * width) <= averages["spacing"][0] * (1 + 1e-9))
    differences = []
    for above in (0.05, 0.10, 0.15, 0.20):
        centre, wall = centre_and_walls(row_profile(vertical, y, bed_height + above), x, width)
        numbers[f"freeboard_centre_at_surface_plus_{above:.2f}_m_per_s"] = centre
        numbers[f"freeboard_wall_peak_at_surface_plus_{above:.2f}_m_per_s"] = wall
        differences.append(wall - centre)
    numbers["freeboard_centre_lowest_near_surface"] = int(differences[0] > 0.0)
    numbers["freeboard_difference_shrinks_with_height"] = int(all(np.diff(differences) < 0.0))
    toward = 0.0
    for height in (bed_height + spacing_y, bed_height + 2.0 * spacing_y):
        lateral = row_profile(horizontal, y, height)
        toward += np.mean(np.sign(lateral) == np.sign(x - 0.5 * width)) / 2.0
    numbers["toward_walls_fraction"] = float(toward)
    centre, wall = centre_and_walls(row_profile(vertical, y, 0.28), x, width)
    numbers["centre_at_0.28_m_per_s"] = centre
    numbers["wall_peak_at_0.28_m_per_s"] = wall

    # The tracks are cut at the window's end, so that a run taken on past it (jet-5.64-long) does not
    # lengthen them.
    rows = read_csv(os.path.join(run_dir, "bubbles.csv"))
    rows = rows[rows["time_s"] <= high]
    rises, eruptions = [], 0
    for track in np.unique(rows["track"]).astype(int):
        mine = rows[rows["track"] == track]
        if not (low <= mine["time_s"][0] <= high) or len(mine) < MIN_FRAMES or mine["lowest_m"][0] > BIRTH_HEIGHT:
            continue
        rises.append(np.polyfit(mine["time_s"], mine["centroid_y_m"], 1)[0])
        last = np.argmin(np.abs(surface["time_s"] - mine["time_s"][-1]))
        if mine["highest_m"][-1] >= surface["mean_height_m"][last] - ERUPTION_CELLS * spacing_y and \
                mine["time_s"][-1] < rows["time_s"].max():
            eruptions += 1
    numbers["orifice_bubble_tracks"] = len(rises)
    # The eruptions of `freeboard analyse eruptions` (docs/eruption-patterns.md) when its table is
    # there: every bubble whose dome breaks in the window, also bubbles born before it. Otherwise the
    # estimate from the orifice tracks above.
    table = os.path.join(run_dir, "from-snapshots", "eruptions.csv")
    numbers["eruptions_from_analysis_table"] = int(os.path.exists(table))
    if os.path.exists(table):
        events = read_csv(table)
        if "eruption_time_s" not in (events.dtype.names or ()):
            print(f"validation_table: {table}: no column eruption_time_s (not a table of analyse eruptions?)",
                  file=sys.stderr)
            sys.exit(2)
        times = events["eruption_time_s"][np.isfinite(events["eruption_time_s"])]
        eruptions = int(np.sum((times >= start) & (times <= end)))
    numbers["eruptions"] = eruptions
    numbers["median_rise_velocity_m_per_s"] = float(np.median(rises)) if rises else float("nan")
    numbers["slow_bubble_fraction"] = float(np.mean(np.array(rises) < interstitial_minimum)) if rises else float("nan")
    return numbers


def trend_numbers(numbers_by_velocity):
    """The Fig. 5b changes between consecutive jet velocities (see the module text)."""
    velocities = sorted(numbers_by_velocity)
    trend, changes = {}, []
    for low, high in zip(velocities, velocities[1:]):
        centre = numbers_by_velocity[high]["centre_at_0.28_m_per_s"] - numbers_by_velocity[low]["centre_at_0.28_m_per_s"]
        wall = numbers_by_velocity[high]["wall_peak_at_0.28_m_per_s"] - numbers_by_velocity[low]["wall_peak_at_0.28_m_per_s"]
        trend[f"{low:g}_to_{high:g}.centre_change_m_per_s"] = centre
        trend[f"{low:g}_to_{high:g}.wall_change_m_per_s"] = wall
        changes.append((centre, wall))
    if len(changes) >= 2:
        (first_centre, first_wall), (next_centre, next_wall) = changes[0], changes[1]
        trend["first_step_as_paper"] = float(first_centre < 0.0 and first_wall > 0.0)
        trend["trend_reverses"] = float(next_centre * first_centre < 0.0 and next_wall * first_wall < 0.0)
    return trend


def main(out_prefix, interstitial_minimum, runs):
    lines = ["run,quantity,value"]
    numbers_by_velocity = {}
    for label, run_dir, averages_path in runs:
        numbers = run_numbers(run_dir, averages_path, interstitial_minimum)
        numbers_by_velocity[float(label)] = numbers
        for quantity, value in numbers.items():
            lines.append(f"{label},{quantity},{value:.6g}")
            print(f"{label}.{quantity}={value:.6g}")
    for quantity, value in trend_numbers(numbers_by_velocity).items():
        lines.append(f"trend,{quantity},{value:.6g}")
        print(f"trend.{quantity}={value:.6g}")
    save_text(out_prefix + ".csv", "\n".join(lines) + "\n")


def self_test():
    """The trend rows on made-up centre and wall values: the paper's pattern (centre down and walls up from
    3.64 to 5.64 m/s, both turned round at 8.64 m/s), a monotone one, and the differences themselves."""
    def values(centre, wall):
        return {"centre_at_0.28_m_per_s": centre, "wall_peak_at_0.28_m_per_s": wall}
    paper = trend_numbers({3.64: values(1.0, 0.8), 5.64: values(0.7, 1.1), 8.64: values(0.9, 1.0)})
    # Differences of numbers given to two decimals: round-off only.
    assert abs(paper["3.64_to_5.64.centre_change_m_per_s"] + 0.3) < 1e-12, paper
    assert abs(paper["5.64_to_8.64.wall_change_m_per_s"] + 0.1) < 1e-12, paper
    assert paper["first_step_as_paper"] == 1.0 and paper["trend_reverses"] == 1.0, paper
    monotone = trend_numbers({3.64: values(1.0, 0.8), 5.64: values(0.7, 1.1), 8.64: values(0.5, 1.3)})
    assert monotone["first_step_as_paper"] == 1.0 and monotone["trend_reverses"] == 0.0, monotone
    # The walls falling on the first step: not the paper's pattern, whatever the centre does.
    opposite = trend_numbers({3.64: values(1.0, 1.2), 5.64: values(0.7, 1.1), 8.64: values(0.9, 1.3)})
    assert opposite["first_step_as_paper"] == 0.0, opposite
    # Two runs give the differences only.
    assert "trend_reverses" not in trend_numbers({3.64: values(1.0, 0.8), 5.64: values(0.7, 1.1)})
    print("validation_table_self_test=passed")


if __name__ == "__main__":
    if sys.argv[1:] == ["--self-test"]:
        self_test()
    elif len(sys.argv) < 4:
        sys.exit(__doc__)
    else:
        runs = []
        for argument in sys.argv[3:]:
            label, run_dir, *averages = argument.split("=", 2)
            runs.append((label, run_dir, averages[0] if averages else os.path.join(run_dir, "averages.h5")))
        main(sys.argv[1], float(sys.argv[2]), runs)
