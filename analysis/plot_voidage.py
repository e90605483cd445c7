"""Solid fraction 1 - eps of one snapshot with the superficial gas velocity as vectors (reference paper
Fig. 3b style), slab cell layer k = 0. Usage: plot_voidage.py SNAPSHOT.h5 OUT.png [VECTOR_STRIDE]"""
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

from atomic_output import save_figure
from freeboard_h5 import read_gas


def main(snapshot, picture, stride=2):
    gas = read_gas(snapshot)
    x, y = gas["x"], gas["y"]
    solid_fraction = 1.0 - gas["void_fraction"][0]
    superficial = gas["superficial_velocity"][0]
    width = gas["cells"][0] * gas["spacing"][0]
    height = gas["cells"][1] * gas["spacing"][1]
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
    axes.set_title(f"t = {gas['time']:.4f} s\nsuperficial gas velocity, largest {peak:.2f} m/s")
    figure.colorbar(image, ax=axes, label="solid fraction 1 - eps [-]", shrink=0.8)
    save_figure(figure, picture)


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2], int(sys.argv[3]) if len(sys.argv) > 3 else 2)
