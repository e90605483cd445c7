"""Minimum fluidization velocity of a bed from a stepped packed-branch run (cases/paper-bed/fluidisation.toml).

For each inflow level (the whole-plate segments of the y-low side, in the run's resolved case) the
pressure drop from the inflow face to the top gas row, minus the gas's own hydrostatic column, is
averaged over the snapshots in the second half of the level. The inflow-face pressure is extrapolated
linearly from the two bottom rows (the drop to the bottom cell centre misses the particles below it:
docs/fluidisation-plateau.md). The packed branch dp = a U + b U^2 (viscous and inertial drag, least
squares) meets the buoyant weight over the cross-section, N m g (1 - rho_g / rho_p) / A, at U_mf.
The bed's voidage is 1 - N V_p / (A H), H the height under which 99.5 % of the particle centres lie
plus a radius; U_mf / eps is the interstitial value the reference paper quotes (1.68 m/s).
The gas fields are the depth average over the cell layers of a 3D run, or cell layer K with --layer K.
Writes OUT_PREFIX.csv (U, dp per level) and OUT_PREFIX.png, prints key=value lines."""
import glob
import math
import os

import numpy as np

from freeboard_analysis.command_line import new_parser, run_command
from freeboard_analysis.errors import InputError
from freeboard_analysis.freeboard_h5 import read_case, read_gas, read_particles
from freeboard_analysis.layers import add_layer_option, plane
from freeboard_analysis.output import pyplot, save_csv, save_figure

COMMAND = "fluidisation-curve"
SUMMARY = "minimum fluidization velocity of a stepped packed-branch run (PNG, CSV)"


def parse(argv):
    parser = new_parser(COMMAND, __doc__)
    parser.add_argument("run_dir", metavar="RUN_DIR", help="the run folder of cases/paper-bed/fluidisation.toml or alike")
    parser.add_argument("out_prefix", metavar="OUT_PREFIX", help="writes OUT_PREFIX.png and OUT_PREFIX.csv")
    add_layer_option(parser)
    return parser.parse_args(argv)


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


def pressure_drop(gas, gravity, layer=None, path="snapshot"):
    """Inflow face to the top row, row-averaged, minus the gas column [Pa]."""
    pressure = plane(gas["pressure"], layer, path).mean(axis=1)
    density = plane(gas["density"], layer, path).mean(axis=1)
    top = len(pressure) - 2
    dy = gas["spacing"][1]
    inflow_face = pressure[0] + 0.5 * (pressure[0] - pressure[1])
    return inflow_face - pressure[top] - density[top] * gravity * (top + 0.5) * dy


def run(options):
    run_dir, out_prefix, layer = options.run_dir, options.out_prefix, options.layer
    if not os.path.isdir(run_dir):
        raise InputError(f"{run_dir}: no such run folder")
    snapshots = sorted(glob.glob(os.path.join(run_dir, "particles_*.h5")))
    if not snapshots:
        raise InputError(f"{run_dir}: no snapshots (particles_NNNNNN.h5)")
    case = read_case(snapshots[0])
    try:
        levels = levels_of(case)
        gravity = -case["domain"]["gravity"][1]
        diameter = case["particles"]["diameter"]
        solid_density = case["particles"]["density"]
        width, depth = case["domain"]["size"][0], case["domain"]["size"][2]
    except (KeyError, IndexError, TypeError) as error:
        raise InputError(f"{snapshots[0]}: the case in /run/case_text lacks {error}") from None
    area = width * depth
    particles = read_particles(snapshots[0])
    count = len(particles["id"])
    particle_volume = math.pi * diameter ** 3 / 6.0
    gas0 = read_gas(snapshots[0])
    gas_density = float(plane(gas0["density"], layer, snapshots[0])[-2].mean())
    weight = count * particle_volume * solid_density * gravity * (1.0 - gas_density / solid_density) / area
    heights = np.sort(particles["position"][:, 1])
    bed_height = heights[int(0.995 * (count - 1))] + 0.5 * diameter
    bed_voidage = 1.0 - count * particle_volume / (area * bed_height)

    rows = []
    for start, end, velocity in levels:
        drops = []
        for path in snapshots:
            gas = read_gas(path)
            if start + 0.5 * (end - start) - 1e-9 <= gas["time"] <= end + 1e-9:
                drops.append(pressure_drop(gas, gravity, layer, path))
        if drops:
            rows.append((velocity, float(np.mean(drops)), len(drops)))
    if not rows:
        raise InputError(f"{run_dir}: no inflow level with snapshots in its second half (a stepped run has "
                         "whole-plate segments of the y-low inflow)")
    velocities = np.array([row[0] for row in rows])
    drops = np.array([row[1] for row in rows])
    design = np.column_stack([velocities, velocities ** 2])
    (a, b), *_ = np.linalg.lstsq(design, drops, rcond=None)
    minimum = (-a + math.sqrt(a * a + 4.0 * b * weight)) / (2.0 * b)

    table = np.array([(row[0], row[1], row[2]) for row in rows])
    save_csv(out_prefix + ".csv", table, "superficial_velocity_m_per_s,pressure_drop_pa,samples")
    plt = pyplot()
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



def main(argv):
    return run_command(COMMAND, parse, run, argv)
