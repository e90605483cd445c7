"""Minimum fluidization velocity of a bed from a stepped packed-branch run (cases/paper-bed/fluidisation.toml).

For each inflow level (the whole-plate segments of the y-low side, in the run's resolved case) the
pressure drop from the inflow face to the top gas row, minus the gas's own hydrostatic column, is
averaged over the snapshots in the second half of the level. The inflow-face pressure is extrapolated
linearly from the two bottom rows (the drop to the bottom cell centre misses the particles below it:
docs/fluidisation-plateau.md). The packed branch dp = a U + b U^2 (viscous and inertial drag, least
squares) meets the buoyant weight over the cross-section, N m g (1 - rho_g / rho_p) / A, at U_mf.
The bed's voidage is 1 - N V_p / (A H), H the height under which 99.5 % of the particle centres lie
plus a radius; U_mf / eps is the interstitial value the reference paper quotes (1.68 m/s).
Writes OUT.csv (U, dp per level) and OUT.png, prints key=value lines.
Usage: fluidisation_curve.py RUN_DIR OUT_PREFIX"""
import glob
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

from atomic_output import save_csv, save_figure
from freeboard_h5 import read_case, read_gas, read_particles


def levels_of(case):
    """(start, end, superficial velocity) of each whole-plate level of the y-low inflow, in time order."""
    width = case["domain"]["size"][0]
    segments = []
    for boundary in case.get("boundary", []):
        if boundary["side"] != "y-low":
            continue
        for segment in boundary.get("segment", []):
            if segment["from"][0] <= 0.0 and segment["to"][0] >= width:
                segments.append((segment["start_time"], segment["superficial_velocity"]))
    segments.sort()
    end_time = case["run"]["end_time"]
    return [(start, segments[k + 1][0] if k + 1 < len(segments) else end_time, velocity)
            for k, (start, velocity) in enumerate(segments)]


def pressure_drop(gas, gravity):
    """Inflow face to the top row, row-averaged, minus the gas column [Pa]."""
    pressure = gas["pressure"][0].mean(axis=1)
    density = gas["density"][0].mean(axis=1)
    top = len(pressure) - 2
    dy = gas["spacing"][1]
    inflow_face = pressure[0] + 0.5 * (pressure[0] - pressure[1])
    return inflow_face - pressure[top] - density[top] * gravity * (top + 0.5) * dy


def main(run_dir, out_prefix):
    snapshots = sorted(glob.glob(os.path.join(run_dir, "particles_*.h5")))
    case = read_case(snapshots[0])
    gravity = -case["domain"]["gravity"][1]
    diameter = case["particles"]["diameter"]
    solid_density = case["particles"]["density"]
    width, depth = case["domain"]["size"][0], case["domain"]["size"][2]
    area = width * depth
    particles = read_particles(snapshots[0])
    count = len(particles["id"])
    particle_volume = math.pi * diameter ** 3 / 6.0
    gas0 = read_gas(snapshots[0])
    gas_density = float(gas0["density"][0][-2].mean())
    weight = count * particle_volume * solid_density * gravity * (1.0 - gas_density / solid_density) / area
    heights = np.sort(particles["position"][:, 1])
    bed_height = heights[int(0.995 * (count - 1))] + 0.5 * diameter
    bed_voidage = 1.0 - count * particle_volume / (area * bed_height)

    rows = []
    for start, end, velocity in levels_of(case):
        drops = []
        for path in snapshots:
            gas = read_gas(path)
            if start + 0.5 * (end - start) - 1e-9 <= gas["time"] <= end + 1e-9:
                drops.append(pressure_drop(gas, gravity))
        if drops:
            rows.append((velocity, float(np.mean(drops)), len(drops)))
    velocities = np.array([row[0] for row in rows])
    drops = np.array([row[1] for row in rows])
    design = np.column_stack([velocities, velocities ** 2])
    (a, b), *_ = np.linalg.lstsq(design, drops, rcond=None)
    minimum = (-a + math.sqrt(a * a + 4.0 * b * weight)) / (2.0 * b)

    table = np.array([(row[0], row[1], row[2]) for row in rows])
    save_csv(out_prefix + ".csv", table, "superficial_velocity_m_per_s,pressure_drop_pa,samples")
    figure, axes = plt.subplots(figsize=(6, 4))
    fit = np.linspace(0.0, 1.2 * minimum, 100)
    axes.plot(velocities, drops, "o", label="Freeboard, packed levels")
    axes.plot(fit, a * fit + b * fit ** 2, "-", label="a U + b U^2")
    axes.axhline(weight, color="grey", linestyle="--", label="buoyant weight / area")
    axes.axvline(minimum, color="tab:red", linestyle=":", label=f"U_mf = {minimum:.3f} m/s")
    axes.set_xlabel("superficial velocity U [m/s]")
    axes.set_ylabel("pressure drop [Pa]")
    axes.legend()
    save_figure(figure, out_prefix + ".png")

    print(f"particles={count}\nbed_height_m={bed_height:.5f}\nbed_voidage={bed_voidage:.4f}")
    print(f"weight_over_area_pa={weight:.2f}")
    for velocity, drop, samples in rows:
        print(f"level_u={velocity:g} pressure_drop_pa={drop:.2f} samples={samples}")
    print(f"fit_a={a:.6g}\nfit_b={b:.6g}")
    print(f"minimum_fluidization_superficial_m_per_s={minimum:.4f}")
    print(f"minimum_fluidization_interstitial_m_per_s={minimum / bed_voidage:.4f}")


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
