"""The reference paper's Fig. 5a: the time-averaged interstitial gas velocity of a run, vectors with the
vertical component in colour, from averages.h5; the depth average over the cell layers of a 3D run, or
cell layer K with --layer K. Writes OUT_PREFIX.png and OUT_PREFIX.csv (x, y, <u_x>, <u_y>, <eps> per cell)."""
import numpy as np

from freeboard_analysis.command_line import new_parser, run_command
from freeboard_analysis.freeboard_h5 import read_averages
from freeboard_analysis.layers import add_layer_option, describe, plane
from freeboard_analysis.output import pyplot, save_csv, save_figure

COMMAND = "plot-average-gas"
SUMMARY = "time-averaged interstitial gas velocity of a run, Fig. 5a (PNG, CSV)"


def parse(argv):
    parser = new_parser(COMMAND, __doc__)
    parser.add_argument("averages", metavar="AVERAGES.h5", help="a run's time averages (RUN_DIR/averages.h5)")
    parser.add_argument("out_prefix", metavar="OUT_PREFIX", help="writes OUT_PREFIX.png and OUT_PREFIX.csv")
    parser.add_argument("top", metavar="TOP_M", type=float, nargs="?", help="top of the picture [m] (default: the domain's)")
    add_layer_option(parser)
    return parser.parse_args(argv)


def run(options):
    averages = read_averages(options.averages)
    top = options.top
    x, y = averages["x"], averages["y"]
    velocity = plane(averages["interstitial_velocity"], options.layer, options.averages)
    void_fraction = plane(averages["void_fraction"], options.layer, options.averages)
    grid_x, grid_y = np.meshgrid(x, y)
    width = averages["cells"][0] * averages["spacing"][0]
    height = top if top is not None else averages["cells"][1] * averages["spacing"][1]
    plt = pyplot()
    figure, axes = plt.subplots(figsize=(6, 6 * height / width + 1.2))
    limit = np.nanmax(np.abs(velocity[..., 1]))
    image = axes.pcolormesh(x, y, velocity[..., 1], cmap="coolwarm", vmin=-limit, vmax=limit, shading="nearest")
    stride = 2
    axes.quiver(grid_x[::stride, ::stride], grid_y[::stride, ::stride], velocity[::stride, ::stride, 0],
                velocity[::stride, ::stride, 1], angles="xy", width=0.002)
    axes.set_aspect("equal")
    axes.set_ylim(0.0, height)
    axes.set_xlabel("x [m]")
    axes.set_ylabel("y [m]")
    n_layers = averages["void_fraction"].shape[0]
    layers = "" if n_layers == 1 else f", {describe(options.layer, n_layers)}"
    axes.set_title(f"time-averaged interstitial gas velocity{layers}\n{averages['first_sample_time']:.2f}-"
                   f"{averages['last_sample_time']:.2f} s, {averages['n_samples']} samples")
    figure.colorbar(image, ax=axes, label="<u_y> interstitial [m/s]", shrink=0.8)
    save_figure(figure, options.out_prefix + ".png")
    table = np.column_stack([grid_x.ravel(), grid_y.ravel(), velocity[..., 0].ravel(), velocity[..., 1].ravel(),
                             void_fraction.ravel()])
    save_csv(options.out_prefix + ".csv", table, "x_m,y_m,u_x_m_per_s,u_y_m_per_s,void_fraction")


def main(argv):
    return run_command(COMMAND, parse, run, argv)
