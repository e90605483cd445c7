"""The reference paper's Fig. 5b: the time-averaged vertical interstitial gas velocity against x at one
height (0.28 m in the paper) for several runs on one plot, from their averages.h5, interpolated linearly
between the two cell rows around the height; the depth average over the cell layers of a 3D run, or
cell layer K with --layer K. Writes OUT_PREFIX.png and OUT_PREFIX.csv (x and one column per run) and
prints the centre and wall values of each run as key=value lines."""
import argparse

import numpy as np

from freeboard_analysis.command_line import new_parser, run_command
from freeboard_analysis.errors import InputError
from freeboard_analysis.freeboard_h5 import read_averages
from freeboard_analysis.layers import add_layer_option, plane
from freeboard_analysis.output import pyplot, save_csv, save_figure

COMMAND = "plot-velocity-profiles"
SUMMARY = "time-averaged vertical gas velocity against x at one height, Fig. 5b (PNG, CSV)"


def labelled_run(text):
    """LABEL=RUN_DIR/averages.h5 as (label, path)."""
    label, separator, path = text.partition("=")
    if not separator or not label or not path:
        raise argparse.ArgumentTypeError(f"'{text}' is not LABEL=AVERAGES.h5")
    return label, path


def parse(argv):
    parser = new_parser(COMMAND, __doc__)
    parser.add_argument("height", metavar="HEIGHT_M", type=float, help="the height of the profile [m]")
    parser.add_argument("out_prefix", metavar="OUT_PREFIX", help="writes OUT_PREFIX.png and OUT_PREFIX.csv")
    parser.add_argument("runs", metavar="LABEL=AVERAGES.h5", type=labelled_run, nargs="+",
                        help="a run's label and its time averages (RUN_DIR/averages.h5)")
    add_layer_option(parser)
    return parser.parse_args(argv)


def profile_at(averages, height, layer=None, path="averages"):
    """<u_y>(x) at `height` [m], linear between the cell centres around it."""
    y = averages["y"]
    if len(y) < 2:
        raise InputError(f"{path}: {len(y)} cell row(s), a profile needs two")
    row = int(np.clip(np.searchsorted(y, height) - 1, 0, len(y) - 2))
    weight = (height - y[row]) / (y[row + 1] - y[row])
    vertical = plane(averages["interstitial_velocity"], layer, path)[..., 1]
    return (1.0 - weight) * vertical[row] + weight * vertical[row + 1]


def run(options):
    height, runs = options.height, options.runs
    all_averages = [read_averages(path) for _, path in runs]
    plt = pyplot()
    figure, axes = plt.subplots(figsize=(7, 4))
    columns, header, x = [], ["x_m"], None
    for (label, path), averages in zip(runs, all_averages):
        if x is not None and len(averages["x"]) != len(x):
            raise InputError(f"{path}: {len(averages['x'])} cells along x, the first run has {len(x)}")
        x = averages["x"]
        profile = profile_at(averages, height, options.layer, path)
        axes.plot(x, profile, "-o", markersize=3, label=f"{label} ({averages['sampled_time']:.2f} s averaged)")
        columns.append(profile)
        header.append(f"u_y_{label}_m_per_s")
    axes.axhline(0.0, color="grey", linewidth=0.5)
    axes.set_xlabel("x [m]")
    axes.set_ylabel(f"<u_y> at y = {height} m [m/s]")
    axes.legend()
    save_figure(figure, options.out_prefix + ".png")
    save_csv(options.out_prefix + ".csv", np.column_stack([x] + columns), ",".join(header))
    for (label, _), profile in zip(runs, columns):
        middle = len(profile) // 2
        print(f"run={label} centre_m_per_s={profile[middle]:.4f} left_wall_m_per_s={profile[0]:.4f} "
              f"right_wall_m_per_s={profile[-1]:.4f}")


def main(argv):
    return run_command(COMMAND, parse, run, argv)
