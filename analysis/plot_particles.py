"""Particles of one snapshot seen through the slab's front wall, coloured by speed (reference paper
Fig. 3a style). Usage: plot_particles.py SNAPSHOT.h5 OUT.png"""
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

from atomic_output import save_figure
from freeboard_h5 import read_case, read_particles


def main(snapshot, picture):
    data = read_particles(snapshot)
    width = read_case(snapshot)["domain"]["size"][0]
    x, y = data["position"][:, 0], data["position"][:, 1]
    speed = np.linalg.norm(data["velocity"], axis=1)
    top = max(y.max() + 0.01, 0.02)
    figure, axes = plt.subplots(figsize=(6, 6 * top / width + 1.2))
    # Marker area in points^2 so that a sphere is drawn at its size on the x axis.
    points_per_metre = figure.get_figwidth() * 72 * 0.8 / width
    size = (2 * data["radius"] * points_per_metre) ** 2
    image = axes.scatter(x, y, s=size, c=speed, cmap="viridis", linewidths=0)
    axes.set_xlim(0, width)
    axes.set_ylim(0, top)
    axes.set_aspect("equal")
    axes.set_xlabel("x [m]")
    axes.set_ylabel("y [m]")
    axes.set_title(f"t = {data['time']:.4f} s, {len(x)} particles")
    figure.colorbar(image, ax=axes, label="speed [m/s]", shrink=0.8)
    save_figure(figure, picture)


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
