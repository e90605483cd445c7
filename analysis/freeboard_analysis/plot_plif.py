"""A PLIF-like picture of one snapshot: the mass fraction of a tracer (the tagged orifice gas, like the
acetone of a PLIF experiment), the interstitial gas velocity as vectors and the bubble outlines (void
fraction 0.8, the bubble threshold of the diagnostics), reference paper Fig. 1(b, c) style; the depth
average over the cell layers of a 3D run, or cell layer K with --layer K.
Writes OUT.png and OUT.csv (x, y, mass fraction, void fraction, u_x, u_y per cell)."""
import os

import numpy as np

from freeboard_analysis.command_line import new_parser, run_command
from freeboard_analysis.errors import InputError
from freeboard_analysis.freeboard_h5 import read_gas, read_tracers
from freeboard_analysis.layers import add_plane_options, describe, plane
from freeboard_analysis.output import pyplot, save_csv, save_figure

COMMAND = "plot-plif"
SUMMARY = "tracer mass fraction, gas velocity and bubble outlines of a snapshot (PNG, CSV)"
BUBBLE_VOID_FRACTION = 0.8


def parse(argv):
    parser = new_parser(COMMAND, __doc__)
    parser.add_argument("snapshot", metavar="SNAPSHOT.h5", help="a snapshot of a coupled run with tracers")
    parser.add_argument("picture", metavar="OUT.png", help="the picture to write; the CSV goes beside it as OUT.csv")
    parser.add_argument("tracer", metavar="TRACER", nargs="?", help="tracer name (default: the first)")
    add_plane_options(parser)
    return parser.parse_args(argv)


def choose_tracer(tracers, tracer, path):
    """The tracer to draw: `tracer`, or the first; an InputError when the file has none or not that one."""
    if not tracers:
        raise InputError(f"{path}: no tracer fields (/gas/tracer_names): the case has no [tracer]")
    if tracer is None:
        return next(iter(tracers))
    if tracer not in tracers:
        raise InputError(f"{path}: no tracer '{tracer}' (the file has {', '.join(tracers)})")
    return tracer


def planes(gas, tracers, tracer, layer, path):
    """The planes a PLIF picture shows: (mass fraction, void fraction, interstitial velocity)."""
    return (plane(tracers[tracer], layer, path), plane(gas["void_fraction"], layer, path),
            plane(gas["interstitial_velocity"], layer, path))


def draw(axes, gas, tracers, tracer, stride=2, top=None, layer=None, path="snapshot"):
    """Draws the picture into `axes`; returns the colour mesh for a colour bar."""
    mass_fraction, void_fraction, velocity = planes(gas, tracers, tracer, layer, path)
    edges_x = gas["origin"][0] + np.arange(gas["cells"][0] + 1) * gas["spacing"][0]
    edges_y = gas["origin"][1] + np.arange(gas["cells"][1] + 1) * gas["spacing"][1]
    image = axes.pcolormesh(edges_x, edges_y, mass_fraction, cmap="inferno", vmin=0.0, vmax=1.0, shading="flat")
    grid_x, grid_y = np.meshgrid(gas["x"], gas["y"])
    axes.quiver(grid_x[::stride, ::stride], grid_y[::stride, ::stride], velocity[::stride, ::stride, 0],
                velocity[::stride, ::stride, 1], color="white", angles="xy", width=0.003, alpha=0.8)
    if void_fraction.min() < BUBBLE_VOID_FRACTION < void_fraction.max():
        axes.contour(grid_x, grid_y, void_fraction, levels=[BUBBLE_VOID_FRACTION], colors="deepskyblue", linewidths=1.2)
    axes.set_aspect("equal")
    axes.set_xlim(edges_x[0], edges_x[-1])
    axes.set_ylim(edges_y[0], top if top is not None else edges_y[-1])
    axes.set_xlabel("x [m]")
    axes.set_ylabel("y [m]")
    axes.set_title(f"t = {gas['time']:.3f} s")
    return image


def write_csv(path, gas, tracers, tracer, layer=None, source="snapshot"):
    mass_fraction, void_fraction, velocity = planes(gas, tracers, tracer, layer, source)
    grid_x, grid_y = np.meshgrid(gas["x"], gas["y"])
    table = np.column_stack([grid_x.ravel(), grid_y.ravel(), mass_fraction.ravel(), void_fraction.ravel(),
                             velocity[..., 0].ravel(), velocity[..., 1].ravel()])
    save_csv(path, table, "x_m,y_m,mass_fraction,void_fraction,u_x_m_per_s,u_y_m_per_s")


def run(options):
    gas = read_gas(options.snapshot)
    tracers = read_tracers(options.snapshot)
    tracer = choose_tracer(tracers, options.tracer, options.snapshot)
    width = gas["cells"][0] * gas["spacing"][0]
    height = gas["cells"][1] * gas["spacing"][1]
    plt = pyplot()
    figure, axes = plt.subplots(figsize=(6, 6 * height / width + 1.2))
    image = draw(axes, gas, tracers, tracer, options.stride, layer=options.layer, path=options.snapshot)
    n_layers = gas["void_fraction"].shape[0]
    layers = "" if n_layers == 1 else f" ({describe(options.layer, n_layers)})"
    axes.set_title(f"t = {gas['time']:.4f} s: {tracer}{layers}\ngas velocity (white), bubbles eps = 0.8 (blue)")
    figure.colorbar(image, ax=axes, label=f"{tracer} mass fraction [-]", shrink=0.8)
    save_figure(figure, options.picture)
    write_csv(os.path.splitext(options.picture)[0] + ".csv", gas, tracers, tracer, options.layer, options.snapshot)


def main(argv):
    return run_command(COMMAND, parse, run, argv)
