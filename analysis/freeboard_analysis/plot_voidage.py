"""Solid fraction 1 - eps of one snapshot with the superficial gas velocity as vectors (reference paper
Fig. 3b style): the depth average over the cell layers of a 3D run, or cell layer K with --layer K."""
import numpy as np

from freeboard_analysis.command_line import new_parser, run_command
from freeboard_analysis.freeboard_h5 import read_gas
from freeboard_analysis.layers import add_plane_options, describe, plane
from freeboard_analysis.output import pyplot, save_figure

COMMAND = "plot-voidage"
SUMMARY = "solid fraction and superficial gas velocity of a snapshot (PNG)"


def parse(argv):
    parser = new_parser(COMMAND, __doc__)
    parser.add_argument("snapshot", metavar="SNAPSHOT.h5", help="a snapshot of a coupled run (with /gas)")
    parser.add_argument("picture", metavar="OUT.png", help="the picture to write")
    add_plane_options(parser)
    return parser.parse_args(argv)


def run(options):
    gas = read_gas(options.snapshot)
    stride = options.stride
    x, y = gas["x"], gas["y"]
    solid_fraction = 1.0 - plane(gas["void_fraction"], options.layer, options.snapshot)
    superficial = plane(gas["superficial_velocity"], options.layer, options.snapshot)
    width = gas["cells"][0] * gas["spacing"][0]
    height = gas["cells"][1] * gas["spacing"][1]
    plt = pyplot()
    figure, axes = plt.subplots(figsize=(6, 6 * height / width + 1.2))
    edges_x = gas["origin"][0] + np.arange(gas["cells"][0] + 1) * gas["spacing"][0]
    edges_y = gas["origin"][1] + np.arange(gas["cells"][1] + 1) * gas["spacing"][1]
    image = axes.pcolormesh(edges_x, edges_y, solid_fraction, cmap="Greys", vmin=0.0, vmax=0.65, shading="flat")
    grid_x, grid_y = np.meshgrid(x, y)
    axes.quiver(grid_x[::stride, ::stride], grid_y[::stride, ::stride], superficial[::stride, ::stride, 0],
                superficial[::stride, ::stride, 1], color="tab:red", angles="xy", width=0.003)
    axes.set_aspect("equal")
    axes.set_xlim(edges_x[0], edges_x[-1])
    axes.set_ylim(edges_y[0], edges_y[-1])
    axes.set_xlabel("x [m]")
    axes.set_ylabel("y [m]")
    peak = np.abs(superficial[..., :2]).max()
    n_layers = gas["void_fraction"].shape[0]
    layers = "" if n_layers == 1 else f", {describe(options.layer, n_layers)}"
    axes.set_title(f"t = {gas['time']:.4f} s{layers}\nsuperficial gas velocity, largest {peak:.2f} m/s")
    figure.colorbar(image, ax=axes, label="solid fraction 1 - eps [-]", shrink=0.8)
    save_figure(figure, options.picture)


def main(argv):
    return run_command(COMMAND, parse, run, argv)
