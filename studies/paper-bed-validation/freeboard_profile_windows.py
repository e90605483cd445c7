"""How steady the paper's freeboard statement is over the averaging window: the time-averaged vertical
interstitial gas velocity of the run's gas frames (gas_NNNNNN.h5, every 5 ms) over PARTS equal parts of
[FROM_S, TO_S], and over the whole, with for each the centre value and the near-wall peak at the mean
bed surface + 0.05, 0.10, 0.15 and 0.20 m, their difference (wall minus centre), and whether the
difference shrinks with height: the numbers of validation_table.py (same centre, wall band and
interpolation), computed on sub-windows so that one can tell a statement that holds in every part from
one that a few events decide.

The frames sample the gas every 5 ms, the run's averages.h5 at every gas step (0.1 ms); over the whole
window the two agree to the sampling noise, which the script prints (whole_vs_averages_max_difference)
when RUN_DIR/averages.h5, or an averages-START-ENDs.h5 kept there by a resume past the run's end,
covers the same window. The mean surface is the window's (bed_surface.csv),
the same height for every part, so the parts are compared at the same heights.
Writes OUT.csv (part, from, to, frames, height above the surface, centre, wall, difference) and prints
key=value lines.
Usage: freeboard_profile_windows.py RUN_DIR FROM_S TO_S PARTS OUT"""
import glob
import os
import sys

import numpy as np

from freeboard_analysis.output import save_text
from freeboard_analysis.freeboard_h5 import read_averages, read_gas, read_gas_time
from validation_table import centre_and_walls, read_csv, row_profile

HEIGHTS_ABOVE_SURFACE = (0.05, 0.10, 0.15, 0.20)   # [m], the rows of validation_table.py


def frame_times(run_dir):
    """(time, path) of every gas frame of the run, in time order."""
    return sorted((read_gas_time(path), path) for path in glob.glob(os.path.join(run_dir, "gas_[0-9]*.h5")))


def mean_vertical_velocity(paths):
    """The mean over `paths` of the depth-averaged vertical interstitial velocity (ny, nx), the cell-centre
    x and y and the width of the domain."""
    total = None
    for path in paths:
        gas = read_gas(path)
        vertical = gas["interstitial_velocity"][..., 1].mean(axis=0)
        total = vertical if total is None else total + vertical
    return total / len(paths), gas["x"], gas["y"], float(gas["cells"][0] * gas["spacing"][0])


def differences(vertical, x, y, width, bed_height):
    """(height above the surface, centre, wall peak, wall - centre) at each of HEIGHTS_ABOVE_SURFACE."""
    rows = []
    for above in HEIGHTS_ABOVE_SURFACE:
        centre, wall = centre_and_walls(row_profile(vertical, y, bed_height + above), x, width)
        rows.append((above, centre, wall, wall - centre))
    return rows


def main(run_dir, start, end, n_parts, out_prefix):
    frames = [(time, path) for time, path in frame_times(run_dir) if start <= time <= end]
    if len(frames) < 2 * n_parts:
        sys.exit(f"freeboard_profile_windows: {run_dir} has {len(frames)} gas frames in [{start}, {end}] s, "
                 f"fewer than two per part for {n_parts} parts")
    surface = read_csv(os.path.join(run_dir, "bed_surface.csv"))
    in_window = (surface["time_s"] >= start) & (surface["time_s"] <= end)
    bed_height = float(surface["mean_height_m"][in_window].mean())
    print(f"frames={len(frames)}\nmean_bed_height_m={bed_height:.6g}")

    lines = ["part,from_s,to_s,frames,above_surface_m,centre_m_per_s,wall_m_per_s,difference_m_per_s"]
    edges = np.linspace(start, end, n_parts + 1)
    parts = [(f"{index + 1}", low, high) for index, (low, high) in enumerate(zip(edges[:-1], edges[1:]))]
    parts.append(("whole", start, end))
    whole = None
    for label, low, high in parts:
        last = label == "whole" or high == end
        paths = [path for time, path in frames if low <= time and (time <= high if last else time < high)]
        vertical, x, y, width = mean_vertical_velocity(paths)
        rows = differences(vertical, x, y, width, bed_height)
        for above, centre, wall, difference in rows:
            lines.append(f"{label},{low:.6g},{high:.6g},{len(paths)},{above:.2f},{centre:.6g},{wall:.6g},{difference:.6g}")
        shrinks = all(np.diff([row[3] for row in rows]) < 0.0)
        print(f"part_{label}.from_s={low:.6g}\npart_{label}.to_s={high:.6g}\npart_{label}.frames={len(paths)}")
        print(f"part_{label}.differences_m_per_s=" + " ".join(f"{row[3]:.3f}" for row in rows))
        print(f"part_{label}.centre_lowest_near_surface={int(rows[0][3] > 0.0)}\npart_{label}.difference_shrinks_with_height={int(shrinks)}")
        if label == "whole":
            whole = rows
    for averages_path in [os.path.join(run_dir, "averages.h5")] + sorted(glob.glob(os.path.join(run_dir, "averages-*s.h5"))):
        if not os.path.exists(averages_path):
            continue
        averages = read_averages(averages_path)
        if abs(averages["first_sample_time"] - start) < 0.01 and abs(averages["last_sample_time"] - end) < 0.01:
            every_step = differences(averages["interstitial_velocity"][0][..., 1], averages["x"], averages["y"],
                                     float(averages["cells"][0] * averages["spacing"][0]), bed_height)
            largest = max(abs(a[3] - b[3]) for a, b in zip(whole, every_step))
            print(f"whole_vs_averages_max_difference_m_per_s={largest:.3g}")
            break
    save_text(out_prefix + ".csv", "\n".join(lines) + "\n")


if __name__ == "__main__":
    if len(sys.argv) != 6:
        sys.exit(__doc__)
    main(sys.argv[1], float(sys.argv[2]), float(sys.argv[3]), int(sys.argv[4]), sys.argv[5])
