"""Particles of one snapshot seen through the slab's front wall, coloured by speed (reference paper
Fig. 3a style): every particle by default, or with --layer K those whose centres lie in gas cell layer K
(z between K dz and (K + 1) dz, dz the case's domain depth over its flow cells along z)."""
import numpy as np

from freeboard_analysis.command_line import new_parser, run_command
from freeboard_analysis.errors import InputError
from freeboard_analysis.freeboard_h5 import read_case, read_particles
from freeboard_analysis.layers import check_layer
from freeboard_analysis.output import pyplot, save_figure

COMMAND = "plot-particles"
SUMMARY = "particles of a snapshot coloured by speed (PNG)"


def parse(argv):
    parser = new_parser(COMMAND, __doc__)
    parser.add_argument("snapshot", metavar="SNAPSHOT.h5", help="a particle snapshot (particles_NNNNNN.h5, final.h5)")
    parser.add_argument("picture", metavar="OUT.png", help="the picture to write")
    parser.add_argument("--layer", type=int, metavar="K",
                        help="only the particles in gas cell layer K (0 .. nz-1, from z = 0); default: all of them")
    return parser.parse_args(argv)


def in_layer(z, layer, case, path):
    """True for the particle centres z [m] in gas cell layer `layer` of the case's grid."""
    try:
        depth = case["domain"]["size"][2]
        n_layers = case.get("flow", {}).get("cells", [1, 1, 1])[2]
    except (KeyError, IndexError, TypeError):
        raise InputError(f"{path}: the case in /run/case_text has no domain.size") from None
    check_layer(layer, n_layers, path)
    spacing = depth / n_layers
    return (z >= layer * spacing) & (z < (layer + 1) * spacing)


def run(options):
    plt = pyplot()
    data = read_particles(options.snapshot)
    case = read_case(options.snapshot)
    width = case["domain"]["size"][0]
    chosen = slice(None)
    if options.layer is not None:
        chosen = in_layer(data["position"][:, 2], options.layer, case, options.snapshot)
    x, y = data["position"][chosen, 0], data["position"][chosen, 1]
    if len(x) == 0:
        raise InputError(f"{options.snapshot}: no particles to draw"
                         + (f" in cell layer {options.layer}" if options.layer is not None else ""))
    speed = np.linalg.norm(data["velocity"][chosen], axis=1)
    top = max(y.max() + 0.01, 0.02)
    figure, axes = plt.subplots(figsize=(6, 6 * top / width + 1.2))
    # Marker area in points^2 so that a sphere is drawn at its size on the x axis.
    points_per_metre = figure.get_figwidth() * 72 * 0.8 / width
    size = (2 * data["radius"][chosen] * points_per_metre) ** 2
    image = axes.scatter(x, y, s=size, c=speed, cmap="viridis", linewidths=0)
    axes.set_xlim(0, width)
    axes.set_ylim(0, top)
    axes.set_aspect("equal")
    axes.set_xlabel("x [m]")
    axes.set_ylabel("y [m]")
    where = f" in cell layer {options.layer}" if options.layer is not None else ""
    axes.set_title(f"t = {data['time']:.4f} s, {len(x)} particles{where}")
    figure.colorbar(image, ax=axes, label="speed [m/s]", shrink=0.8)
    save_figure(figure, options.picture)


def main(argv):
    return run_command(COMMAND, parse, run, argv)
