"""lammps_bed.py: turns a Freeboard bench bed into a LAMMPS data file and input script with the same physics.

Reads the settled bed that `freeboard bench dem --bed FILE` caches (HDF5, layout in src/io/README.md:
/particles/position N x 3 [m], /particles/radius N [m], /particles/id N) and writes
  - a LAMMPS data file, atom_style sphere: `atom-ID atom-type diameter density x y z` (SI), ids shifted
    by one because LAMMPS ids start at 1;
  - a LAMMPS input (units si) for the contact law of `freeboard bench dem` (src/bench/dem_benchmark.cpp):
    linear spring-dashpot with tangential history and Coulomb friction, k_n = 1000 N/m, k_t = 500 N/m,
    e = 0.94, mu = 0.3, eta_t = eta_n / 2, gravity 9.81 m/s^2, dt = 2.5e-6 s, skin 2.4e-4 m, walls on
    all six faces of the slab (Freeboard has a lid), then `run 1` to set up and `run STEPS` timed.
It does not reproduce Freeboard's integrator (Adams-Bashforth 3; LAMMPS uses velocity Verlet) or its
periodic re-sort by cell (LAMMPS sorts atoms by its own default); both do one force evaluation per step.

Damping. Freeboard's dashpot is eta_n = 2 zeta sqrt(m_eff k_n), zeta = -ln e / sqrt(pi^2 + ln^2 e),
with m_eff = m/2 for a pair of equal particles and m_eff = m at a wall. LAMMPS gran/hooke/history
applies m_eff * gamma_n * v_n, so gamma_n = eta_n / m_eff = 2 zeta sqrt(k_n / m_eff) [1/s]. LAMMPS's
fix wall/gran uses the same formula with m_eff = m; had it been given the pair value
2 zeta sqrt(2 k_n / m), its wall dashpot would be m gamma_n = 2 zeta sqrt(2 k_n m), sqrt(2) times
Freeboard's (twice the pair coefficient). The walls therefore get their own gamma_n = 2 zeta sqrt(k_n / m),
which makes the wall law identical too (for speed it would not matter either way).

Usage: lammps_bed.py BED.h5 DATA_FILE INPUT_FILE STEPS
Prints key=value lines: particles, box_height_m, gamma_n_pair, gamma_n_wall.
"""
import math
import sys

import h5py
import numpy as np

DIAMETER = 1.2e-3  # [m], the reference bed's particles
DENSITY = 2600.0  # [kg/m^3]
JITTER = 0.05  # lattice spacing is d (1 + jitter) in Freeboard's fill
WIDTH, THICKNESS = 0.2001, 0.0096  # [m], the paper's slab
MIN_HEIGHT = 0.5328  # [m], the paper's column height
NORMAL_STIFFNESS, TANGENTIAL_STIFFNESS = 1000.0, 500.0  # [N/m]
RESTITUTION, FRICTION, TANGENTIAL_DAMPING_RATIO = 0.94, 0.3, 0.5
TIME_STEP, SKIN = 2.5e-6, 2.4e-4  # [s], [m]: Freeboard's DemSettings defaults


def sites(length, spacing):
    """Lattice sites along one axis, as dem::sites_per_axis counts them (first site half a spacing in)."""
    free = length - spacing
    return 0 if free < 0.0 else int(math.floor(free / spacing + 1e-9)) + 1


def domain_height(n_particles):
    """Freeboard's bench domain height max(0.5328, 1.5 * lattice fill height) [m] (dem_benchmark.cpp)."""
    spacing = DIAMETER * (1.0 + JITTER)
    per_layer = sites(WIDTH, spacing) * sites(THICKNESS, spacing)  # one layer of the y lattice
    fill_height = ((n_particles + per_layer - 1) // per_layer + 1.0) * spacing
    return max(MIN_HEIGHT, 1.5 * fill_height)


def read_bed(path):
    with h5py.File(path, "r") as bed:
        position = np.asarray(bed["/particles/position"][...], dtype=np.float64)
        radius = np.asarray(bed["/particles/radius"][...], dtype=np.float64)
        ids = np.asarray(bed["/particles/id"][...], dtype=np.int64)
    if position.ndim != 2 or position.shape[1] != 3 or radius.shape != (position.shape[0],):
        sys.exit(f"lammps_bed: {path}: /particles/position must be N x 3 and /particles/radius N, "
                 f"got {position.shape} and {radius.shape}")
    return ids, radius, position


def write_data(path, ids, radius, position, height):
    lines = [
        "LAMMPS data file: settled Freeboard bench bed (atom_style sphere, SI units)",
        "",
        f"{len(ids)} atoms",
        "1 atom types",
        "",
        f"0.0 {WIDTH!r} xlo xhi",
        f"0.0 {height!r} ylo yhi",
        f"0.0 {THICKNESS!r} zlo zhi",
        "",
        "Atoms # sphere",
        "",
    ]
    lines += [f"{i + 1} 1 {2.0 * r!r} {DENSITY!r} {x!r} {y!r} {z!r}"
              for i, r, (x, y, z) in zip(ids.tolist(), radius.tolist(), position.tolist())]
    with open(path, "w") as out:
        out.write("\n".join(lines) + "\n")


def dashpot_rates():
    """gamma_n [1/s] for a particle pair (m_eff = m/2) and for a wall (m_eff = m)."""
    log_e = math.log(RESTITUTION)
    zeta = -log_e / math.sqrt(math.pi ** 2 + log_e ** 2)
    mass = DENSITY * math.pi * DIAMETER ** 3 / 6.0
    return 2.0 * zeta * math.sqrt(NORMAL_STIFFNESS / (0.5 * mass)), 2.0 * zeta * math.sqrt(NORMAL_STIFFNESS / mass)


def write_input(path, data_file, steps, height, gamma_pair, gamma_wall):
    def law(gamma_n):
        # dampflag 1: Freeboard damps the tangential spring too, with eta_t = 0.5 eta_n.
        return (f"{NORMAL_STIFFNESS!r} {TANGENTIAL_STIFFNESS!r} {gamma_n!r} "
                f"{TANGENTIAL_DAMPING_RATIO * gamma_n!r} {FRICTION!r} 1")

    text = f"""# Freeboard bench bed in LAMMPS: written by bench/lammps_bed.py, see its header for the physics.
units           si
atom_style      sphere
boundary        f f f
# The bed fills only the bottom of a tall, thin box: split it across its width, never its height.
processors      * 1 1
# Dashpots need ghost velocities; newton off lets each rank compute its cross-boundary pairs itself, so no
# forces or shear history travel back (the usual setting for granular runs).
newton          off
comm_modify     vel yes
read_data       {data_file}

pair_style      gran/hooke/history {law(gamma_pair)}
pair_coeff      * *
timestep        {TIME_STEP!r}
neighbor        {SKIN!r} bin
neigh_modify    delay 0 every 1 check yes

fix             integrate all nve/sphere
fix             gravity all gravity 9.81 vector 0 -1 0
# The wall dashpot uses m_eff = m, so the wall rate differs from the pair one (see lammps_bed.py).
fix             wall_x all wall/gran hooke/history {law(gamma_wall)} xplane 0.0 {WIDTH!r}
fix             wall_y all wall/gran hooke/history {law(gamma_wall)} yplane 0.0 {height!r}
fix             wall_z all wall/gran hooke/history {law(gamma_wall)} zplane 0.0 {THICKNESS!r}

# Coordination number (particle-particle contacts per particle, walls excluded), as Freeboard counts it;
# only evaluated on thermo steps, so it costs nothing measurable.
compute         contacts all contact/atom
compute         mean_contacts all reduce ave c_contacts
thermo_style    custom step atoms ke c_mean_contacts
thermo          1000

# Set-up (first neighbour build, ghost exchange) outside the timed loop, as Freeboard does.
run             1
run             {steps}
"""
    with open(path, "w") as out:
        out.write(text)


def main(argv):
    if len(argv) != 5:
        sys.exit("usage: lammps_bed.py BED.h5 DATA_FILE INPUT_FILE STEPS")
    bed_path, data_path, input_path, steps = argv[1], argv[2], argv[3], int(argv[4])
    ids, radius, position = read_bed(bed_path)
    height = domain_height(len(ids))
    if position[:, 1].max() + radius.max() > height:
        sys.exit(f"lammps_bed: {bed_path}: a particle reaches y = {position[:, 1].max():.4f} m, above the lid at {height:.4f} m")
    gamma_pair, gamma_wall = dashpot_rates()
    write_data(data_path, ids, radius, position, height)
    write_input(input_path, data_path, steps, height, gamma_pair, gamma_wall)
    print(f"particles={len(ids)}\nbox_height_m={height:.6g}\ngamma_n_pair={gamma_pair:.6g}\ngamma_n_wall={gamma_wall:.6g}")


if __name__ == "__main__":
    main(sys.argv)
