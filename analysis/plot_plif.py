"""A PLIF-like picture of one snapshot: the mass fraction of a tracer (the tagged orifice gas, like the
acetone of a PLIF experiment) in the slab's cell layer k = 0, the interstitial gas velocity as vectors and
the bubble outlines (void fraction 0.8, the bubble threshold of the diagnostics), reference paper
Fig. 1(b, c) style. Writes OUT.png and OUT.csv (x, y, mass fraction, void fraction, u_x, u_y per cell).
Usage: plot_plif.py SNAPSHOT.h5 OUT.png [TRACER] [VECTOR_STRIDE]"""
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

from atomic_output import save_csv, save_figure
from freeboard_h5 import read_gas, read_tracers

BUBBLE_VOID_FRACTION = 0.8


def draw(axes, gas, tracers, tracer, stride=2, top=None):
    """Draws the picture into `axes`; returns the colour mesh for a colour bar."""
    edges_x = gas["origin"][0] + np.arange(gas["cells"][0] + 1) * gas["spacing"][0]
    edges_y = gas["origin"][1] + np.arange(gas["cells"][1] + 1) * gas["spacing"][1]
    image = axes.pcolormesh(edges_x, edges_y, tracers[tracer][0], cmap="inferno", vmin=0.0, vmax=1.0, shading="flat")
    grid_x, grid_y = np.meshgrid(gas["x"], gas["y"])
    velocity = gas["interstitial_velocity"][0]
    axes.quiver(grid_x[::stride, ::stride], grid_y[::stride, ::stride], velocity[::stride, ::stride, 0],
                velocity[::stride, ::stride, 1], color="white", angles="xy", width=0.003, alpha=0.8)
    void_fraction = gas["void_fraction"][0]
    if void_fraction.min() < BUBBLE_VOID_FRACTION < void_fraction.max():
        axes.contour(grid_x, grid_y, void_fraction, levels=[BUBBLE_VOID_FRACTION], colors="deepskyblue", linewidths=1.2)
    axes.set_aspect("equal")
    axes.set_xlim(edges_x[0], edges_x[-1])
    axes.set_ylim(edges_y[0], top if top is not None else edges_y[-1])
    axes.set_xlabel("x [m]")
    axes.set_ylabel("y [m]")
    axes.set_title(f"t = {gas['time']:.3f} s")
    return image


def write_csv(path, gas, tracers, tracer):
    grid_x, grid_y = np.meshgrid(gas["x"], gas["y"])
    velocity = gas["interstitial_velocity"][0]
    table = np.column_stack([grid_x.ravel(), grid_y.ravel(), tracers[tracer][0].ravel(), gas["void_fraction"][0].ravel(),
                             velocity[..., 0].ravel(), velocity[..., 1].ravel()])
    save_csv(path, table, "x_m,y_m,mass_fraction,void_fraction,u_x_m_per_s,u_y_m_per_s")


def main(snapshot, picture, tracer=None, stride=2):
    gas = read_gas(snapshot)
    tracers = read_tracers(snapshot)
    tracer = tracer or next(iter(tracers))
    width = gas["cells"][0] * gas["spacing"][0]
    height = gas["cells"][1] * gas["spacing"][1]
    figure, axes = plt.subplots(figsize=(6, 6 * height / width + 1.2))
    image = draw(axes, gas, tracers, tracer, stride)
    axes.set_title(f"t = {gas['time']:.4f} s: {tracer}\ngas velocity (white), bubbles eps = 0.8 (blue)")
    figure.colorbar(image, ax=axes, label=f"{tracer} mass fraction [-]", shrink=0.8)
    save_figure(figure, picture)
    write_csv(os.path.splitext(picture)[0] + ".csv", gas, tracers, tracer)


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2], sys.argv[3] if len(sys.argv) > 3 else None, int(sys.argv[4]) if len(sys.argv) > 4 else 2)
