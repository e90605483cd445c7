"""Bubble statistics of a run with bubble tracking (bubbles.csv, bed_surface.csv): rise velocity against
size, the bubble frequency at the orifice and the bed height.

A track's rise velocity is the least-squares slope of its centroid height over its frames (tracks seen in
at least MIN_FRAMES frames); its size is the median equivalent diameter. Orifice bubbles are tracks born
with their lowest cell within BIRTH_HEIGHT of the distributor; their number over the window is the
frequency. The bed height is the time mean of the mean surface height. Reference lines: the 2D rise
velocity 0.48 sqrt(g D) (Pyle & Harrison, physics.md 8.2, unverified) and, if given, the interstitial
U_mf (bubbles slower than it are "slow", the gas uses them as a short cut).
Writes OUT.csv (one row per track) and OUT.png, prints key=value lines.
Usage: bubble_statistics.py RUN_DIR OUT_PREFIX [FROM_S] [TO_S] [INTERSTITIAL_UMF]"""
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

from atomic_output import save_csv, save_figure

MIN_FRAMES = 4
BIRTH_HEIGHT = 0.02  # [m]


def read_csv(path):
    table = np.genfromtxt(path, delimiter=",", names=True)
    return np.atleast_1d(table)


def track_statistics(run_dir, start=0.0, stop=1e4):
    """The tracks of RUN_DIR born in [start, stop] (see the module text): a table with one row per track
    (track, birth_s, last_s, birth_lowest_m, frames, diameter_m, rise_velocity_m_per_s), the window's
    duration [s], the orifice frequency [Hz] and the mean bed height [m]."""
    rows = read_csv(os.path.join(run_dir, "bubbles.csv"))
    surface = read_csv(os.path.join(run_dir, "bed_surface.csv"))
    window = (surface["time_s"] >= start) & (surface["time_s"] <= stop)
    duration = surface["time_s"][window].max() - surface["time_s"][window].min() if window.any() else 0.0
    tracks = []
    for track in np.unique(rows["track"]).astype(int):
        mine = rows[rows["track"] == track]
        if not (start <= mine["time_s"][0] <= stop) or len(mine) < MIN_FRAMES:
            continue
        slope = np.polyfit(mine["time_s"], mine["centroid_y_m"], 1)[0]
        tracks.append((track, mine["time_s"][0], mine["time_s"][-1], mine["lowest_m"][0], len(mine),
                       float(np.median(mine["equivalent_diameter_m"])), slope))
    table = np.array(tracks) if tracks else np.zeros((0, 7))
    n_orifice = int(np.sum(table[:, 3] < BIRTH_HEIGHT))
    frequency = n_orifice / duration if duration > 0 else float("nan")
    bed_height = float(surface["mean_height_m"][window].mean()) if window.any() else float("nan")
    return {"table": table, "duration": duration, "orifice_bubbles": n_orifice, "frequency": frequency,
            "bed_height": bed_height}


def main(run_dir, out_prefix, start=0.0, stop=1e4, interstitial_minimum=None):
    statistics = track_statistics(run_dir, start, stop)
    table, duration = statistics["table"], statistics["duration"]
    has_tracks = len(table) > 0
    save_csv(out_prefix + ".csv", table, "track,birth_s,last_s,birth_lowest_m,frames,diameter_m,rise_velocity_m_per_s")
    frequency, bed_height = statistics["frequency"], statistics["bed_height"]

    figure, axes = plt.subplots(figsize=(6, 4))
    if has_tracks:
        axes.plot(table[:, 5] * 1e3, table[:, 6], "o", label="Freeboard tracks")
        sizes = np.linspace(0.0, max(table[:, 5].max(), 0.01), 50)
        axes.plot(sizes * 1e3, 0.48 * np.sqrt(9.81 * sizes), "-", label="0.48 sqrt(g D)")
    if interstitial_minimum:
        axes.axhline(interstitial_minimum, color="grey", linestyle="--", label="interstitial U_mf")
    axes.set_xlabel("equivalent diameter D [mm]")
    axes.set_ylabel("rise velocity [m/s]")
    axes.legend()
    save_figure(figure, out_prefix + ".png")

    print(f"window_s={duration:.4f}\ntracks={len(table)}\norifice_bubbles={statistics['orifice_bubbles']}")
    print(f"orifice_frequency_hz={frequency:.3f}\nmean_bed_height_m={bed_height:.4f}")
    if has_tracks:
        print(f"median_rise_velocity_m_per_s={float(np.median(table[:, 6])):.4f}")
        print(f"median_diameter_m={float(np.median(table[:, 5])):.4f}")
        if interstitial_minimum:
            print(f"slow_bubbles={int(np.sum(table[:, 6] < interstitial_minimum))}")


if __name__ == "__main__":
    a = sys.argv[1:]
    main(a[0], a[1], float(a[2]) if len(a) > 2 else 0.0, float(a[3]) if len(a) > 3 else 1e4,
         float(a[4]) if len(a) > 4 else None)
