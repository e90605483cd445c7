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
Writes OUT.csv (run, quantity, value) and prints the same as key=value lines.
Usage: validation_table.py OUT_PREFIX INTERSTITIAL_UMF LABEL=RUN_DIR [LABEL=RUN_DIR ...]"""
import os
import sys

import numpy as np

from atomic_output import save_text
from freeboard_h5 import read_averages

WALL_BAND = 0.03       # [m] "near the walls"
MIN_FRAMES = 4
BIRTH_HEIGHT = 0.02    # [m] tracks born this close to the distributor are orifice bubbles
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


def run_numbers(run_dir, interstitial_minimum):
    averages = read_averages(os.path.join(run_dir, "averages.h5"))
    x, y = averages["x"], averages["y"]
    spacing_y = float(averages["spacing"][1])
    width = float(averages["cells"][0] * averages["spacing"][0])
    vertical = averages["interstitial_velocity"][0][..., 1]
    horizontal = averages["interstitial_velocity"][0][..., 0]
    start, end = averages["first_sample_time"], averages["last_sample_time"]
    numbers = {"averaging_from_s": start, "averaging_to_s": end, "averaged_s": averages["sampled_time"]}

    surface = read_csv(os.path.join(run_dir, "bed_surface.csv"))
    window = (surface["time_s"] >= start) & (surface["time_s"] <= end)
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

    rows = read_csv(os.path.join(run_dir, "bubbles.csv"))
    rises, eruptions = [], 0
    for track in np.unique(rows["track"]).astype(int):
        mine = rows[rows["track"] == track]
        if not (start <= mine["time_s"][0] <= end) or len(mine) < MIN_FRAMES or mine["lowest_m"][0] > BIRTH_HEIGHT:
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


def main(out_prefix, interstitial_minimum, runs):
    lines = ["run,quantity,value"]
    for label, run_dir in runs:
        for quantity, value in run_numbers(run_dir, interstitial_minimum).items():
            lines.append(f"{label},{quantity},{value:.6g}")
            print(f"{label}.{quantity}={value:.6g}")
    save_text(out_prefix + ".csv", "\n".join(lines) + "\n")


if __name__ == "__main__":
    main(sys.argv[1], float(sys.argv[2]), [tuple(argument.split("=", 1)) for argument in sys.argv[3:]])
