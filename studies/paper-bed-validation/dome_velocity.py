"""The gas velocity along the dome of a bubble about to erupt, from one snapshot (the reference paper's
Fig. 4 statement: fairly constant along the dome and directed radially).

The bubble is the largest connected region of void fraction above THRESHOLD that does not reach the
freeboard (4-neighbour connectivity in the cell layer k = 0, the rule of src/diagnostics/bubbles.hpp).
Its dome is the set of dense cells (void fraction <= THRESHOLD) that touch the bubble from above or the
side in its upper half (cell centre above the bubble's centroid). In each dome cell the interstitial gas
velocity gives a speed and the angle between the velocity and the radial direction from the centroid.
Prints key=value lines: the dome's cells, mean speed, coefficient of variation of the speed (std / mean),
mean and largest |angle to radial|, the bubble's top and the local bed surface above it; writes OUT.csv
(one row per dome cell: x, y, polar angle from vertical, speed, angle to radial) and OUT.png (the solid
fraction with the dome's velocity vectors).
Usage: dome_velocity.py SNAPSHOT.h5 OUT_PREFIX [THRESHOLD]"""
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

from freeboard_analysis.output import save_csv, save_figure
from freeboard_analysis.freeboard_h5 import read_gas
from freeboard_analysis.regions import regions


def main(snapshot, out_prefix, threshold=0.8):
    gas = read_gas(snapshot)
    eps = gas["void_fraction"][0]
    velocity = gas["interstitial_velocity"][0]
    x, y = gas["x"], gas["y"]
    labels, count = regions(eps > threshold)
    open_to_top = set(labels[-1][labels[-1] > 0])
    sizes = [(np.sum(labels == k), k) for k in range(1, count + 1) if k not in open_to_top]
    if not sizes:
        print("bubbles=0")
        return
    _, bubble = max(sizes)
    inside = labels == bubble
    rows, columns = np.nonzero(inside)
    centre = np.array([x[columns].mean(), y[rows].mean()])
    dome = np.zeros_like(inside)
    for j, i in zip(rows, columns):
        for dj, di in ((1, 0), (0, 1), (0, -1)):
            n = (j + dj, i + di)
            if 0 <= n[0] < eps.shape[0] and 0 <= n[1] < eps.shape[1] and not inside[n] and eps[n] <= threshold:
                dome[n] = True
    dome &= (y[:, None] > centre[1])
    samples = []
    for j, i in zip(*np.nonzero(dome)):
        offset = np.array([x[i], y[j]]) - centre
        u = velocity[j, i, :2]
        speed = float(np.hypot(*u))
        cosine = float(np.dot(u, offset) / (speed * np.hypot(*offset) + 1e-30))
        samples.append((x[i], y[j], np.degrees(np.arctan2(offset[0], offset[1])), speed,
                        np.degrees(np.arccos(np.clip(cosine, -1.0, 1.0)))))
    table = np.array(samples)
    save_csv(out_prefix + ".csv", table, "x_m,y_m,polar_angle_deg,speed_m_per_s,angle_to_radial_deg")
    dense_rows = [np.nonzero(eps[:, i] <= threshold)[0] for i in range(len(x))]
    surface = [y[r.max()] + 0.5 * gas["spacing"][1] if len(r) else 0.0 for r in dense_rows]
    apex_column = columns[np.argmax(rows)]

    figure, axes = plt.subplots(figsize=(5, 6))
    axes.imshow(1.0 - eps, origin="lower", cmap="Greys", vmin=0.0, vmax=0.65,
                extent=[x[0] - 0.5 * gas["spacing"][0], x[-1] + 0.5 * gas["spacing"][0],
                        y[0] - 0.5 * gas["spacing"][1], y[-1] + 0.5 * gas["spacing"][1]])
    axes.quiver(table[:, 0], table[:, 1], velocity[dome][:, 0], velocity[dome][:, 1], color="red", angles="xy")
    axes.plot(*centre, "b+", markersize=10)
    axes.set_ylim(max(0.0, centre[1] - 0.1), min(y[-1], y[rows.max()] + 0.1))
    axes.set_title(f"t = {gas['time']:.4f} s: dome gas velocity")
    axes.set_xlabel("x [m]")
    axes.set_ylabel("y [m]")
    save_figure(figure, out_prefix + ".png")

    speeds, angles = table[:, 3], table[:, 4]
    print(f"time_s={gas['time']:.6g}\nbubble_cells={int(inside.sum())}\ndome_cells={len(table)}")
    print(f"bubble_top_m={y[rows.max()]:.4f}\nsurface_above_apex_m={surface[apex_column]:.4f}")
    print(f"mean_speed_m_per_s={speeds.mean():.4f}\nspeed_variation={speeds.std() / speeds.mean():.4f}")
    print(f"mean_angle_to_radial_deg={angles.mean():.2f}\nlargest_angle_to_radial_deg={angles.max():.2f}")


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2], float(sys.argv[3]) if len(sys.argv) > 3 else 0.8)
