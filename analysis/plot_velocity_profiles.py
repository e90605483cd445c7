"""The reference paper's Fig. 5b: the time-averaged vertical interstitial gas velocity against x at one
height (0.28 m in the paper) for several runs on one plot, from their averages.h5, interpolated linearly
between the two cell rows around the height. Writes OUT.png and OUT.csv (x and one column per run).
Usage: plot_velocity_profiles.py HEIGHT_M OUT_PREFIX LABEL=RUN_DIR/averages.h5 [LABEL=...]"""
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

from atomic_output import save_csv, save_figure
from freeboard_h5 import read_averages


def profile_at(averages, height):
    """<u_y>(x) at `height` [m], linear between the cell centres around it."""
    y = averages["y"]
    row = int(np.clip(np.searchsorted(y, height) - 1, 0, len(y) - 2))
    weight = (height - y[row]) / (y[row + 1] - y[row])
    vertical = averages["interstitial_velocity"][0][..., 1]
    return (1.0 - weight) * vertical[row] + weight * vertical[row + 1]


def main(height, out_prefix, runs):
    figure, axes = plt.subplots(figsize=(7, 4))
    columns, header, x = [], ["x_m"], None
    for label, path in runs:
        averages = read_averages(path)
        x = averages["x"]
        profile = profile_at(averages, height)
        axes.plot(x, profile, "-o", markersize=3, label=f"{label} ({averages['sampled_time']:.2f} s averaged)")
        columns.append(profile)
        header.append(f"u_y_{label}_m_per_s")
    axes.axhline(0.0, color="grey", linewidth=0.5)
    axes.set_xlabel("x [m]")
    axes.set_ylabel(f"<u_y> at y = {height} m [m/s]")
    axes.legend()
    save_figure(figure, out_prefix + ".png")
    save_csv(out_prefix + ".csv", np.column_stack([x] + columns), ",".join(header))
    for (label, _), profile in zip(runs, columns):
        middle = len(profile) // 2
        print(f"run={label} centre_m_per_s={profile[middle]:.4f} left_wall_m_per_s={profile[0]:.4f} "
              f"right_wall_m_per_s={profile[-1]:.4f}")


if __name__ == "__main__":
    runs = [tuple(argument.split("=", 1)) for argument in sys.argv[3:]]
    main(float(sys.argv[1]), sys.argv[2], runs)
