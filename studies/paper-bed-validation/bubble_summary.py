"""Bubble statistics of the reference bed against the jet velocity: for each run, over one
window, the tracks' rise velocity against size, the bubble frequency at the orifice and the mean bed
height, on one figure of three panels. The per-run numbers are those of the bubble-statistics command
(same tracks, same window rule); this script only sets the runs side by side.
Writes OUT.csv (one row per jet velocity: window, tracks, orifice bubbles, frequency, bed height, median
rise velocity and diameter, slow tracks) and OUT.png, prints key=value lines.
Usage: bubble_summary.py OUT_PREFIX FROM_S TO_S INTERSTITIAL_UMF VELOCITY=RUN_DIR [VELOCITY=RUN_DIR ...]"""
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

from freeboard_analysis.output import save_figure, save_text
from freeboard_analysis.bubble_statistics import track_statistics


def main(out_prefix, start, stop, interstitial_minimum, runs):
    figure, (sizes, frequencies, heights) = plt.subplots(1, 3, figsize=(13, 4))
    lines = ["jet_velocity_m_per_s,window_s,tracks,orifice_bubbles,orifice_frequency_hz,mean_bed_height_m,"
             "median_rise_velocity_m_per_s,median_diameter_m,slow_tracks"]
    velocities, frequency_values, height_values, largest = [], [], [], 0.01
    for velocity, run_dir in sorted(runs):
        statistics = track_statistics(run_dir, start, stop)
        table = statistics["table"]
        median_rise = float(np.median(table[:, 6])) if len(table) else float("nan")
        median_diameter = float(np.median(table[:, 5])) if len(table) else float("nan")
        slow = int(np.sum(table[:, 6] < interstitial_minimum))
        lines.append(f"{velocity:g},{statistics['duration']:.6g},{len(table)},{statistics['orifice_bubbles']},"
                     f"{statistics['frequency']:.6g},{statistics['bed_height']:.6g},{median_rise:.6g},"
                     f"{median_diameter:.6g},{slow}")
        key = f"{velocity:g}"
        print(f"{key}.window_s={statistics['duration']:.4f}\n{key}.tracks={len(table)}\n"
              f"{key}.orifice_frequency_hz={statistics['frequency']:.3f}\n{key}.mean_bed_height_m={statistics['bed_height']:.4f}\n"
              f"{key}.median_rise_velocity_m_per_s={median_rise:.4f}\n{key}.slow_tracks={slow}")
        sizes.plot(table[:, 5] * 1e3, table[:, 6], "o", label=f"jet {velocity:g} m/s")
        velocities.append(velocity)
        frequency_values.append(statistics["frequency"])
        height_values.append(statistics["bed_height"])
        largest = max(largest, float(table[:, 5].max(initial=0.0)))
    diameters = np.linspace(0.0, largest, 50)
    sizes.plot(diameters * 1e3, 0.48 * np.sqrt(9.81 * diameters), "-", color="black", label="0.48 sqrt(g D)")
    sizes.axhline(interstitial_minimum, color="grey", linestyle="--", label="interstitial U_mf")
    sizes.set_xlabel("equivalent diameter D [mm]")
    sizes.set_ylabel("rise velocity [m/s]")
    sizes.legend(fontsize=8)
    frequencies.plot(velocities, frequency_values, "o-")
    frequencies.set_xlabel("jet velocity [m/s]")
    frequencies.set_ylabel("orifice bubble frequency [Hz]")
    heights.plot(velocities, height_values, "o-", label="Freeboard")
    heights.plot([5.64], [0.23], "s", color="black", label="paper, 5.64 m/s")
    heights.set_xlabel("jet velocity [m/s]")
    heights.set_ylabel("mean bed height [m]")
    heights.legend(fontsize=8)
    for panel in (frequencies, heights):
        panel.set_xlim(3.0, 9.5)   # the paper's three jet velocities, 3.64-8.64 m/s
    figure.suptitle(f"bubbles born in {start:g}-{stop:g} s")
    figure.tight_layout()
    save_figure(figure, out_prefix + ".png")
    save_text(out_prefix + ".csv", "\n".join(lines) + "\n")


if __name__ == "__main__":
    if len(sys.argv) < 6:
        sys.exit(__doc__)
    runs = []
    for argument in sys.argv[5:]:
        velocity, run_dir = argument.split("=", 1)
        runs.append((float(velocity), run_dir))
    main(sys.argv[1], float(sys.argv[2]), float(sys.argv[3]), float(sys.argv[4]), runs)
