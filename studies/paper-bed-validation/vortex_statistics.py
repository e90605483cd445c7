"""The freeboard-vortex statistics of a run for docs/validation.md, from the tables of
`freeboard analyse vortices RUN_DIR [--eruptions ERUPTIONS.csv]` in its output directory:
- frames (the n_frames attribute of vortices.h5) and cores per frame; the share of counter-clockwise
  cores (sense +1, seen from +z); the cores' equivalent radius, |circulation| and height above the
  run's mean bed surface (bed_surface.csv of the run, over the frames' span), as median and quartiles;
- tracks: how many, how many live at least MIN_TRACK_FRAMES frames, their lifetime (median, 90th
  percentile) and their mean vertical drift (end - start height over lifetime, median of the long ones);
- counter-rotating pairs: how many, and frames per pair;
- with eruption_vortices.csv: the eruptions matched, how many had the toroidal signature, and how many
  ended in each status (why the others did not).
Writes OUT.csv (quantity, value) and prints the same as key=value lines.
Usage: vortex_statistics.py VORTEX_DIR RUN_DIR OUT_PREFIX"""
import collections
import os
import sys

import numpy as np

from freeboard_analysis.output import save_text
from freeboard_analysis.freeboard_h5 import read_vortices

MIN_TRACK_FRAMES = 3   # a track seen in fewer frames has no lifetime or drift worth a median


def read_table(path):
    """A Freeboard CSV as a dict of columns: numbers as float arrays, text columns as lists of strings."""
    with open(path) as f:
        names = f.readline().strip().split(",")
        rows = [line.rstrip("\n").split(",") for line in f if line.strip()]
    columns = {}
    for k, name in enumerate(names):
        values = [row[k] for row in rows]
        try:
            columns[name] = np.array([float(v) for v in values])
        except ValueError:
            columns[name] = values
    return columns


def quartiles(values):
    """(25th, 50th, 75th) percentiles; NaN for no values."""
    values = np.asarray(values, dtype=float)
    return tuple(np.percentile(values, [25, 50, 75])) if values.size else (np.nan,) * 3


def vortex_statistics(vortex_dir, run_dir):
    cores = read_table(os.path.join(vortex_dir, "vortex_cores.csv"))
    tracks = read_table(os.path.join(vortex_dir, "vortex_tracks.csv"))
    pairs = read_table(os.path.join(vortex_dir, "vortex_pairs.csv"))
    n_frames = int(read_vortices(os.path.join(vortex_dir, "vortices.h5"))["parameters"]["n_frames"])
    values = collections.OrderedDict()
    values["frames"] = n_frames
    n_cores = len(cores["time_s"])
    values["cores"] = n_cores
    values["cores_per_frame"] = n_cores / n_frames if n_frames else np.nan
    values["counter_clockwise_fraction"] = float(np.mean(cores["sense"] > 0)) if n_cores else np.nan
    for name, column in (("equivalent_radius_m", cores["equivalent_radius_m"]),
                         ("abs_circulation_m2_per_s", np.abs(cores["circulation_m2_per_s"]))):
        for label, value in zip(("q25", "median", "q75"), quartiles(column)):
            values[f"core_{name}_{label}"] = value

    # Heights above the mean surface over the span of the vortex frames.
    surface = read_table(os.path.join(run_dir, "bed_surface.csv"))
    if n_cores:
        first, last = cores["time_s"].min(), cores["time_s"].max()
        in_span = (surface["time_s"] >= first - 1e-9) & (surface["time_s"] <= last + 1e-9)
        mean_surface = float(np.mean(surface["mean_height_m"][in_span])) if in_span.any() else np.nan
        values["mean_surface_m"] = mean_surface
        for label, value in zip(("q25", "median", "q75"), quartiles(cores["centre_y_m"] - mean_surface)):
            values[f"core_height_above_mean_surface_m_{label}"] = value

    n_tracks = len(tracks["track"])
    values["tracks"] = n_tracks
    long = tracks["n_frames"] >= MIN_TRACK_FRAMES if n_tracks else np.zeros(0, dtype=bool)
    values["tracks_of_at_least_3_frames"] = int(long.sum())
    lifetime = (tracks["death_time_s"] - tracks["birth_time_s"])[long] if n_tracks else np.zeros(0)
    values["long_track_lifetime_median_s"] = float(np.median(lifetime)) if lifetime.size else np.nan
    values["long_track_lifetime_p90_s"] = float(np.percentile(lifetime, 90)) if lifetime.size else np.nan
    if lifetime.size:
        drift = (tracks["end_y_m"] - tracks["start_y_m"])[long] / np.maximum(lifetime, 1e-12)
        values["long_track_vertical_drift_median_m_per_s"] = float(np.median(drift))
    values["pairs"] = len(pairs["pair"])
    values["pair_frames_median"] = float(np.median(pairs["n_frames"])) if len(pairs["pair"]) else np.nan

    matched = os.path.join(vortex_dir, "eruption_vortices.csv")
    if os.path.exists(matched):
        eruptions = read_table(matched)
        n_eruptions = len(eruptions["eruption"])
        values["eruptions_matched"] = n_eruptions
        values["eruptions_with_toroidal_pair"] = int(np.sum(eruptions["toroidal_pair"] > 0)) if n_eruptions else 0
        for status, count in sorted(collections.Counter(eruptions["status"]).items()):
            values[f"eruption_status_{status}"] = count
    return values


def main(arguments):
    if len(arguments) != 3:
        sys.exit(__doc__)
    vortex_dir, run_dir, out = arguments
    values = vortex_statistics(vortex_dir, run_dir)
    lines = ["quantity,value"] + [f"{key},{value:.6g}" if isinstance(value, float) else f"{key},{value}"
                                  for key, value in values.items()]
    save_text(out + ".csv", "\n".join(lines) + "\n")
    for line in lines[1:]:
        key, value = line.split(",", 1)
        print(f"{key}={value}")
    print(f"output={out}.csv")


if __name__ == "__main__":
    main(sys.argv[1:])
