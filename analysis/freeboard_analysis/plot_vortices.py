"""Freeboard vortices over the gas of one snapshot: the vorticity omega = du_y/dx - du_x/dy of the
interstitial gas velocity (the depth average over the cell layers of a 3D run, as the detector sees it,
or cell layer K with --layer K; central differences) in colour, grey where the cell is not gas (eps <=
the void threshold in some cell of its column, or at or below the column's bed surface at the surface
threshold, as the detector masks it; np.gradient here is for the picture only, the detector's own
differences skip masked cells), the vortex cores of that frame from `freeboard analyse vortices`
(circles of the equivalent radius at the centres: red counter-clockwise, blue clockwise, labelled with
the track id) and the paths of all tracks up to that time."""
import matplotlib
import numpy as np

from freeboard_analysis.command_line import new_parser, run_command
from freeboard_analysis.csv_tables import csv_header
from freeboard_analysis.errors import InputError
from freeboard_analysis.freeboard_h5 import read_gas
from freeboard_analysis.layers import add_layer_option, check_layer, describe, plane
from freeboard_analysis.output import pyplot, save_figure

COMMAND = "plot-vortices"
SUMMARY = "vorticity, vortex cores and their paths over one snapshot (PNG)"
CORE_COLUMNS = ("time_s", "track", "centre_x_m", "centre_y_m", "equivalent_radius_m", "sense")


def parse(argv):
    parser = new_parser(COMMAND, __doc__)
    parser.add_argument("snapshot", metavar="SNAPSHOT.h5", help="a snapshot or gas frame of a coupled run")
    parser.add_argument("cores", metavar="VORTEX_CORES.csv", help="vortex_cores.csv of freeboard analyse vortices")
    parser.add_argument("picture", metavar="OUT.png", help="the picture to write")
    parser.add_argument("void_threshold", metavar="VOID_THRESHOLD", type=float, nargs="?", default=0.95,
                        help="gas cells have eps above this (default 0.95)")
    parser.add_argument("surface_threshold", metavar="SURFACE_THRESHOLD", type=float, nargs="?", default=0.8,
                        help="the bed surface's eps; 0: every height (default 0.8)")
    add_layer_option(parser)
    return parser.parse_args(argv)


def read_cores(path):
    """The rows of vortex_cores.csv as a dict of column arrays (empty arrays for a table without rows)."""
    csv_header(path, CORE_COLUMNS, "vortex_cores.csv of freeboard analyse vortices")
    with open(path) as f:
        names = f.readline().strip().split(",")
        rows = [line for line in f if line.strip()]
    try:
        table = np.loadtxt(rows, delimiter=",", ndmin=2) if rows else np.zeros((0, len(names)))
    except ValueError as error:
        raise InputError(f"{path}: not a table of numbers ({error})") from None
    return {name: table[:, k] for k, name in enumerate(names)}


def bed_surface(void_fraction, y, threshold):
    """y_s per column as the detector finds it (src/diagnostics/bubbles.cpp): going down from the top,
    where the thickness-mean eps first falls to `threshold`, linear between the cell centres; the
    bottom of the domain (y[0] - dy/2) in a column without a dense cell."""
    column = void_fraction.mean(axis=0)   # (ny, nx)
    spacing = y[1] - y[0]
    surface = np.full(column.shape[1], y[0] - 0.5 * spacing)
    for i in range(column.shape[1]):
        for j in range(column.shape[0] - 1, 0, -1):
            upper, lower = column[j, i], column[j - 1, i]
            if lower <= threshold < upper:
                surface[i] = y[j - 1] + (threshold - lower) / (upper - lower) * spacing
                break
    return surface


def run(options):
    void_threshold, surface_threshold = options.void_threshold, options.surface_threshold
    gas = read_gas(options.snapshot)
    dx, dy = gas["spacing"][0], gas["spacing"][1]
    n_layers = gas["void_fraction"].shape[0]
    check_layer(options.layer, n_layers, options.snapshot)
    velocity = plane(gas["interstitial_velocity"], options.layer, options.snapshot)
    layers = gas["void_fraction"] if options.layer is None else gas["void_fraction"][options.layer:options.layer + 1]
    is_gas = (layers > void_threshold).all(axis=0)
    if surface_threshold > 0:
        is_gas &= gas["y"][:, None] > bed_surface(gas["void_fraction"], gas["y"], surface_threshold)[None, :]
    vorticity = np.gradient(velocity[..., 1], dx, axis=1) - np.gradient(velocity[..., 0], dy, axis=0)
    shown = np.where(is_gas, vorticity, np.nan)
    cores = read_cores(options.cores)
    time = gas["time"]

    width = gas["cells"][0] * dx
    height = gas["cells"][1] * dy
    plt = pyplot()
    figure, axes = plt.subplots(figsize=(6, 6 * height / width + 1.2))
    colours = matplotlib.colormaps["coolwarm"].copy()
    colours.set_bad("0.6")
    # The 98th percentile of |omega|: a jet's void in the bed would otherwise wash out the freeboard.
    limit = np.nanpercentile(np.abs(shown), 98) if np.isfinite(shown).any() else 1.0
    limit = limit if limit > 0 else 1.0
    image = axes.pcolormesh(gas["x"], gas["y"], shown, cmap=colours, vmin=-limit, vmax=limit, shading="nearest")
    # Paths: every track's centres up to this frame.
    seen = cores["time_s"] <= time * (1 + 1e-12) + 1e-15
    for track in np.unique(cores["track"][seen]):
        rows = seen & (cores["track"] == track)
        axes.plot(cores["centre_x_m"][rows], cores["centre_y_m"][rows], "-", color="k", linewidth=0.8)
    # This frame's cores: the rows written with this snapshot's time (17 digits, so equal to round-off).
    now = np.abs(cores["time_s"] - time) <= 1e-9 * max(abs(time), 1e-9)
    for k in np.flatnonzero(now):
        colour = "red" if cores["sense"][k] > 0 else "blue"
        centre = (cores["centre_x_m"][k], cores["centre_y_m"][k])
        axes.add_patch(plt.Circle(centre, cores["equivalent_radius_m"][k], fill=False, color=colour, linewidth=1.5))
        axes.plot(*centre, "+", color=colour)
        axes.annotate(str(int(cores["track"][k])), centre, textcoords="offset points", xytext=(4, 4), fontsize=8)
    axes.set_aspect("equal")
    axes.set_xlim(0.0, width)
    axes.set_ylim(0.0, height)
    axes.set_xlabel("x [m]")
    axes.set_ylabel("y [m]")
    where = "" if n_layers == 1 else f", {describe(options.layer, n_layers)}"
    axes.set_title(f"t = {time:.4f} s: {int(now.sum())} vortex cores{where}\n(red counter-clockwise, blue clockwise; "
                   "paths black)", fontsize=10)
    figure.colorbar(image, ax=axes, label="vorticity [1/s]", shrink=0.8)
    save_figure(figure, options.picture)


def main(argv):
    return run_command(COMMAND, parse, run, argv)
