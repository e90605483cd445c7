"""Bubble statistics of a run with bubble tracking (bubbles.csv, bed_surface.csv): rise velocity against
size, the bubble frequency at the orifice and the bed height.

A track's rise velocity is the least-squares slope of its centroid height over its frames (tracks seen in
at least MIN_FRAMES frames); its size is the median equivalent diameter. Orifice bubbles are tracks born
with their lowest cell within BIRTH_HEIGHT of the distributor; their number over the window is the
frequency. The bed height is the time mean of the mean surface height. Reference lines: the 2D rise
velocity 0.48 sqrt(g D) (Pyle & Harrison, physics.md 8.2, unverified) and, if given, the interstitial
U_mf (bubbles slower than it are "slow", the gas uses them as a short cut).
Writes OUT_PREFIX.csv (one row per track) and OUT_PREFIX.png, prints key=value lines."""
import os
import tempfile

import numpy as np

from freeboard_analysis.command_line import new_parser, run_command
from freeboard_analysis.csv_tables import csv_header
from freeboard_analysis.errors import InputError
from freeboard_analysis.output import pyplot, save_csv, save_figure

COMMAND = "bubble-statistics"
SUMMARY = "bubble rise velocity against size, orifice frequency and bed height of a run (PNG, CSV)"
MIN_FRAMES = 4
BIRTH_HEIGHT = 0.02  # [m] tracks born this close to the distributor are orifice bubbles
SURFACE_COLUMNS = ("time_s", "mean_height_m")
BUBBLE_COLUMNS = ("time_s", "track", "centroid_y_m", "lowest_m", "equivalent_diameter_m")


def parse(argv):
    parser = new_parser(COMMAND, __doc__)
    parser.add_argument("run_dir", metavar="RUN_DIR", help="a run folder with bubbles.csv and bed_surface.csv")
    parser.add_argument("out_prefix", metavar="OUT_PREFIX", help="writes OUT_PREFIX.png and OUT_PREFIX.csv")
    parser.add_argument("start", metavar="FROM_S", type=float, nargs="?", default=0.0, help="window start [s] (default 0)")
    parser.add_argument("stop", metavar="TO_S", type=float, nargs="?", default=1e4, help="window end [s] (default: the end)")
    parser.add_argument("interstitial_minimum", metavar="INTERSTITIAL_UMF", type=float, nargs="?",
                        help="interstitial U_mf [m/s]: a reference line and the count of slower bubbles")
    return parser.parse_args(argv)


def read_csv(path, needed=(), kind="a CSV table"):
    csv_header(path, needed, kind)
    table = np.genfromtxt(path, delimiter=",", names=True)
    return np.atleast_1d(table)


def frame_window(frame_times, start, stop):
    """The bounds (low, high) of the bubble frames that belong to [start, stop]: within half a frame
    interval of it, since frame times carry the gas clock's round-off (3.0000000000019 s for the frame at
    3 s) and a window's ends may carry the DEM clock's (2.9999999999710 s)."""
    half_frame = 0.5 * float(np.median(np.diff(frame_times))) if len(frame_times) > 1 else 0.0
    return start - half_frame, stop + half_frame


def track_statistics(run_dir, start=0.0, stop=1e4):
    """The tracks of RUN_DIR born in [start, stop] (see the module text), cut at stop: a table with one row
    per track (track, birth_s, last_s, birth_lowest_m, frames, diameter_m, rise_velocity_m_per_s), the
    window's duration [s], the orifice frequency [Hz] and the mean bed height [m], over the frames of
    frame_window. Cutting the tracks at stop keeps a run that went on past the window (jet-5.64-long)
    from lengthening the window's tracks."""
    if not os.path.isdir(run_dir):
        raise InputError(f"{run_dir}: no such run folder")
    surface = read_csv(os.path.join(run_dir, "bed_surface.csv"), SURFACE_COLUMNS,
                       "the bed surface table of a run with bubble tracking")
    low, high = frame_window(surface["time_s"], start, stop)
    window = (surface["time_s"] >= low) & (surface["time_s"] <= high)
    rows = read_csv(os.path.join(run_dir, "bubbles.csv"), BUBBLE_COLUMNS,
                    "the bubble table of a run with bubble tracking")
    rows = rows[rows["time_s"] <= high]
    duration = surface["time_s"][window].max() - surface["time_s"][window].min() if window.any() else 0.0
    tracks = []
    for track in np.unique(rows["track"]).astype(int):
        mine = rows[rows["track"] == track]
        if not (low <= mine["time_s"][0] <= high) or len(mine) < MIN_FRAMES:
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


def run(options):
    run_dir, out_prefix, start, stop = options.run_dir, options.out_prefix, options.start, options.stop
    interstitial_minimum = options.interstitial_minimum
    statistics = track_statistics(run_dir, start, stop)
    table, duration = statistics["table"], statistics["duration"]
    has_tracks = len(table) > 0
    save_csv(out_prefix + ".csv", table, "track,birth_s,last_s,birth_lowest_m,frames,diameter_m,rise_velocity_m_per_s")
    frequency, bed_height = statistics["frequency"], statistics["bed_height"]

    plt = pyplot()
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


def self_test():
    """A made-up run of 5 ms frames to 3.2 s with the gas clock's round-off on its frame times. One orifice
    bubble rises at 0.5 m/s from 2.9 s and, past the window's end at 3.0 s, at 2 m/s (as when a run is
    taken on): over 1.0-3.0 s its rise velocity must be 0.5 m/s, its last frame the one at 3.0 s, and the
    bed height the mean over the window's 401 frames, those at 1.0 and 3.0 s included."""
    times = np.arange(0, 641) * 0.005 + 1.9e-12
    heights = np.where((times > 0.9995) & (times < 3.0005), 0.25, 0.40)
    with tempfile.TemporaryDirectory() as run_dir:
        with open(os.path.join(run_dir, "bed_surface.csv"), "w") as surface:
            surface.write("time_s,n_bubbles,mean_height_m,lowest_m,highest_m\n")
            for time, height in zip(times, heights):
                surface.write(f"{time:.17g},1,{height},{height},{height}\n")
        with open(os.path.join(run_dir, "bubbles.csv"), "w") as bubbles:
            bubbles.write("time_s,track,n_cells,area,equivalent_diameter_m,centroid_x_m,centroid_y_m,centroid_z_m,"
                          "lowest_m,highest_m\n")
            for time in times[times > 2.8995]:
                y = 0.01 + 0.5 * (min(time, 3.0) - 2.9) + 2.0 * max(time - 3.0, 0.0)
                bubbles.write(f"{time:.17g},7,10,1e-4,0.01,0.1,{y},0.0048,0.0018,{y + 0.005}\n")
        statistics = track_statistics(run_dir, 1.0, 3.0)
    table = statistics["table"]
    assert len(table) == 1, table
    assert abs(table[0, 6] - 0.5) < 1e-9, table          # the slope of the window's 21 frames alone
    assert abs(table[0, 2] - 3.0) < 1e-9, table          # cut at the frame of 3.0 s, not at 3.2 s
    assert abs(statistics["bed_height"] - 0.25) < 1e-12, statistics
    assert abs(statistics["duration"] - 2.0) < 1e-9, statistics
    print("bubble_statistics_self_test=passed")
    return 0


def main(argv):
    return run_command(COMMAND, parse, run, argv)
