"""How far apart two snapshots of the same particles are (final.h5 of two runs, bench/compact-resume.sh):
per particle, matched by id, the largest and the root-mean-square difference of position (in particle
diameters) and velocity, the difference of the mean height and the relative difference of the
kinetic energy; for the gas, the largest pressure difference.
Usage: /usr/bin/python3 bench/state_distance.py FILE_A FILE_B     Prints key=value lines."""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "analysis"))
from freeboard_analysis.freeboard_h5 import has_gas, read_gas, read_particles  # noqa: E402


def by_id(particles):
    order = np.argsort(particles["id"])
    return {name: particles[name][order] for name in ("id", "radius", "position", "velocity")}


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    a, b = (by_id(read_particles(path)) for path in sys.argv[1:])
    if not np.array_equal(a["id"], b["id"]):
        sys.exit("state_distance: the two files hold different particles")
    diameter = 2.0 * float(np.mean(a["radius"]))
    position = np.linalg.norm(a["position"] - b["position"], axis=1) / diameter
    velocity = np.linalg.norm(a["velocity"] - b["velocity"], axis=1)
    # Equal masses for equal radii: the kinetic energy ratio needs no density.
    volume_a, volume_b = a["radius"] ** 3, b["radius"] ** 3
    energy_a = float(np.sum(volume_a * np.sum(a["velocity"] ** 2, axis=1)))
    energy_b = float(np.sum(volume_b * np.sum(b["velocity"] ** 2, axis=1)))
    print(f"particles={len(a['id'])}")
    print(f"largest_position_difference_diameters={position.max():.3e}")
    print(f"rms_position_difference_diameters={np.sqrt(np.mean(position ** 2)):.3e}")
    print(f"largest_velocity_difference_m_per_s={velocity.max():.3e}")
    print(f"rms_velocity_difference_m_per_s={np.sqrt(np.mean(velocity ** 2)):.3e}")
    print(f"rms_velocity_m_per_s={np.sqrt(np.mean(np.sum(a['velocity'] ** 2, axis=1))):.3e}")
    print(f"mean_height_difference_m={abs(np.mean(a['position'][:, 1]) - np.mean(b['position'][:, 1])):.3e}")
    print(f"kinetic_energy_relative_difference={abs(energy_b - energy_a) / energy_a:.3e}")
    if has_gas(sys.argv[1]) and has_gas(sys.argv[2]):
        pressure_a, pressure_b = read_gas(sys.argv[1])["pressure"], read_gas(sys.argv[2])["pressure"]
        print(f"largest_pressure_difference_pa={np.max(np.abs(pressure_a - pressure_b)):.3e}")


main()
