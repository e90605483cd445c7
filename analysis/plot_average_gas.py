"""The reference paper's Fig. 5a: the time-averaged interstitial gas velocity of a run, vectors with the
vertical component in colour (slab cell layer k = 0), from averages.h5. Writes OUT.png and OUT.csv
(x, y, <u_x>, <u_y>, <eps> per cell). Usage: plot_average_gas.py RUN_DIR/averages.h5 OUT_PREFIX [TOP_M]"""
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

from atomic_output import save_csv, save_figure
from freeboard_h5 import read_averages


def main(path, out_prefix, top=None):
    averages = read_averages(path)
    x, y = averages["x"], averages["y"]
    velocity = averages["interstitial_velocity"][0]
    grid_x, grid_y = np.meshgrid(x, y)
    width = averages["cells"][0] * averages["spacing"][0]
    height = top if top is not None else averages["cells"][1] * averages["spacing"][1]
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
    axes.set_title(f"time-averaged interstitial gas velocity\n{averages['first_sample_time']:.2f}-"
                   f"{averages['last_sample_time']:.2f} s, {averages['n_samples']} samples")
    figure.colorbar(image, ax=axes, label="<u_y> interstitial [m/s]", shrink=0.8)
    save_figure(figure, out_prefix + ".png")
    table = np.column_stack([grid_x.ravel(), grid_y.ravel(), velocity[..., 0].ravel(), velocity[..., 1].ravel(),
                             averages["void_fraction"][0].ravel()])
    save_csv(out_prefix + ".csv", table, "x_m,y_m,u_x_m_per_s,u_y_m_per_s,void_fraction")


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2], float(sys.argv[3]) if len(sys.argv) > 3 else None)
