"""The jet start-up of two runs of one case over their common window: the bed surface and the largest
bubble (the start-up bubble) at chosen times, and the start-up bubble's rise velocity, from each run's
bed_surface.csv and bubbles.csv (written every bubbles.interval).

Usage: compare_windows.py RUN_A RUN_B [TIME ...]   (default times 0.15 0.25 0.35 0.45 s)
Prints key=value lines: per run and time the mean surface height, the largest bubble's equivalent
diameter and its top (highest cell), and per run the least-squares rise velocity of the largest
bubble's top between 0.15 s and the window's end; then the differences B - A."""
import sys

import numpy as np


def table(path):
    return np.atleast_1d(np.genfromtxt(path, delimiter=",", names=True))


def at_time(rows, time):
    """The rows of the frame nearest to `time`."""
    frame_times = np.unique(rows["time_s"])
    nearest = frame_times[np.argmin(np.abs(frame_times - time))]
    return rows[np.abs(rows["time_s"] - nearest) < 1e-9]


def largest_bubble_tops(bubbles, start, stop):
    """(time, top) of the largest bubble of every frame in [start, stop]."""
    points = []
    for time in np.unique(bubbles["time_s"]):
        if start - 1e-9 <= time <= stop + 1e-9:
            frame = bubbles[np.abs(bubbles["time_s"] - time) < 1e-9]
            points.append((time, frame["highest_m"][np.argmax(frame["n_cells"])]))
    return np.array(points)


def measures(run, times, stop):
    surface, bubbles = table(run + "/bed_surface.csv"), table(run + "/bubbles.csv")
    values = {}
    for time in times:
        values[f"surface_m_at_{time:g}s"] = float(at_time(surface, time)["mean_height_m"][0])
        frame = at_time(bubbles, time)
        largest = np.argmax(frame["n_cells"])
        values[f"bubble_diameter_m_at_{time:g}s"] = float(frame["equivalent_diameter_m"][largest])
        values[f"bubble_top_m_at_{time:g}s"] = float(frame["highest_m"][largest])
    tops = largest_bubble_tops(bubbles, 0.15, stop)
    values["bubble_top_rise_velocity_m_per_s"] = float(np.polyfit(tops[:, 0], tops[:, 1], 1)[0])
    return values


def main(argv):
    if len(argv) < 2:
        print(__doc__, file=sys.stderr)
        return 2
    runs = argv[:2]
    times = [float(t) for t in argv[2:]] or [0.15, 0.25, 0.35, 0.45]
    stop = min(float(table(run + "/bed_surface.csv")["time_s"][-1]) for run in runs)
    times = [t for t in times if t <= stop + 1e-9]
    print(f"common_window_end_s={stop:.4f}")
    results = [measures(run, times, stop) for run in runs]
    for run, values in zip(runs, results):
        for key, value in values.items():
            print(f"{run.rstrip('/').split('/')[-1]}.{key}={value:.4f}")
    for key in results[0]:
        print(f"difference.{key}={results[1][key] - results[0][key]:.4f}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
