"""What a field plot shows of a 3D run: Freeboard's cell fields are (nz, ny, nx) arrays (vectors
(nz, ny, nx, 3)), and a plot draws one (ny, nx) plane of them. By default that is the depth average,
the mean over the nz cell layers (like a camera looking through the slab's front wall); with --layer K
it is cell layer K alone (0 at the back wall z = 0). A one-layer run (nz = 1) gives its only layer
either way, unchanged to the bit."""
import argparse

from freeboard_analysis.errors import InputError

LAYER_HELP = ("cell layer K of a 3D run (0 .. nz-1, from z = 0); default: the depth average over the nz "
              "layers (the only layer when nz = 1)")


def add_layer_option(parser):
    """Adds --layer K to an argparse parser."""
    parser.add_argument("--layer", type=int, metavar="K", help=LAYER_HELP)


def add_plane_options(parser):
    """Adds the optional VECTOR_STRIDE positional (a gas vector every so many cells, at least 1) and
    --layer K: what every picture of a snapshot's gas plane takes last."""
    parser.add_argument("stride", metavar="VECTOR_STRIDE", type=vector_stride, nargs="?", default=2,
                        help="a vector every this many cells (default 2)")
    add_layer_option(parser)


def vector_stride(text):
    """VECTOR_STRIDE as an integer of at least 1 (argparse reports the refusal and exits 2)."""
    value = int(text)
    if value < 1:
        raise argparse.ArgumentTypeError(f"must be at least 1, got {value}")
    return value


def check_layer(layer, n_layers, path):
    """An InputError unless `layer` is None or lies in 0 .. n_layers-1."""
    if layer is not None and not 0 <= layer < n_layers:
        raise InputError(f"{path}: --layer {layer} is out of range: the run has {n_layers} cell layer(s), "
                         f"0 .. {n_layers - 1}")


def plane(field, layer=None, path="field"):
    """The (ny, nx[, 3]) plane of a (nz, ny, nx[, 3]) cell field: layer `layer`, or with None the mean over
    z (for nz = 1 the layer itself, not a mean, so that its bits stay as written)."""
    check_layer(layer, field.shape[0], path)
    if layer is not None:
        return field[layer]
    return field[0] if field.shape[0] == 1 else field.mean(axis=0)


def describe(layer, n_layers):
    """Words for a plot's title: which plane it shows."""
    if n_layers == 1:
        return "cell layer k = 0"
    return f"cell layer k = {layer} of {n_layers}" if layer is not None else f"mean over {n_layers} cell layers"
