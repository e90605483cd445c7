"""What the package's tests share: small files in Freeboard's layout (src/io/README.md), a snapshot with
particles, gas fields and tracers on nz cell layers and a run's time averages, with fields chosen by
the test; and running a command in this process as a user would from the shell (exit code, standard
output, standard error)."""
import contextlib
import io

import h5py
import numpy as np

from freeboard_analysis.__main__ import main

CASE_TEXT = """[domain]
size = [{width}, {height}, {depth}]
gravity = [0.0, -9.81, 0.0]

[flow]
cells = [{nx}, {ny}, {nz}]
"""


def grid(nx, ny, nz, spacing=(0.01, 0.02, 0.003)):
    """(cells, origin, spacing) arrays of a grid of nx x ny x nz cells."""
    return np.array([nx, ny, nz]), np.zeros(3), np.asarray(spacing, dtype=float)


def write_snapshot(path, void_fraction, velocity, tracer, spacing=(0.01, 0.02, 0.003), positions=None,
                   time=0.25, with_gas=True):
    """A snapshot: the cell fields void_fraction (nz, ny, nx), interstitial velocity (nz, ny, nx, 3)
    (the superficial one is eps times it), one tracer 'orifice_gas' (nz, ny, nx); particles of radius
    1 mm at `positions` (n, 3; default one particle per cell layer); without the gas group if not with_gas."""
    nz, ny, nx = void_fraction.shape
    cells, origin, spacing = grid(nx, ny, nz, spacing)
    if positions is None:
        positions = np.array([[0.5 * spacing[0], 0.5 * spacing[1], (k + 0.5) * spacing[2]] for k in range(nz)])
    n = len(positions)
    with h5py.File(path, "w") as file:
        particles = file.create_group("particles")
        particles.attrs["time"] = time
        particles.attrs["step"] = 10
        particles["id"] = np.arange(n)
        particles["species"] = np.zeros(n, dtype=int)
        particles["radius"] = np.full(n, 0.001)
        particles["position"] = np.asarray(positions, dtype=float)
        particles["velocity"] = np.tile([0.0, 0.1, 0.0], (n, 1))
        particles["angular_velocity"] = np.zeros((n, 3))
        run = file.create_group("run")
        run["case_text"] = CASE_TEXT.format(width=nx * spacing[0], height=ny * spacing[1], depth=nz * spacing[2],
                                            nx=nx, ny=ny, nz=nz)
        if not with_gas:
            return
        gas = file.create_group("gas")
        gas.attrs["time"] = time
        gas["cells"], gas["origin"], gas["spacing"] = cells, origin, spacing
        gas["void_fraction"] = void_fraction
        gas["pressure"] = np.full(void_fraction.shape, 1.0e5)
        gas["density"] = np.full(void_fraction.shape, 1.2)
        gas["interstitial_velocity"] = velocity
        gas["superficial_velocity"] = velocity * void_fraction[..., None]
        gas["velocity_x"] = np.zeros((nz, ny, nx + 1))
        gas["velocity_y"] = np.zeros((nz, ny + 1, nx))
        gas["velocity_z"] = np.zeros((nz + 1, ny, nx))
        gas["tracer_names"] = np.array([b"orifice_gas"])
        gas["tracer_orifice_gas"] = tracer


def write_averages(path, void_fraction, velocity, spacing=(0.01, 0.02, 0.003)):
    """A run's averages.h5 with these averaged void fraction and interstitial velocity fields."""
    nz, ny, nx = void_fraction.shape
    cells, origin, spacing = grid(nx, ny, nz, spacing)
    with h5py.File(path, "w") as file:
        group = file.create_group("averages")
        group["cells"], group["origin"], group["spacing"] = cells, origin, spacing
        group["void_fraction"] = void_fraction
        group["interstitial_velocity"] = velocity
        group["superficial_velocity"] = velocity * void_fraction[..., None]
        group["particle_velocity"] = np.full(velocity.shape, np.nan)
        for name, value in (("start_time", 1.0), ("sampled_time", 2.0), ("first_sample_time", 1.0),
                            ("last_sample_time", 3.0)):
            group.attrs[name] = value
        group.attrs["n_samples"] = 400


def layered_fields(nx=4, ny=5, nz=3):
    """Fields that differ per cell layer k (and along x, i): eps = 0.5 + 0.1 k + 0.01 i,
    u = ((k + 1), i (k + 1), 0), c = 0.2 (k + 1). Their depth averages over nz = 3 layers are
    eps = 0.6 + 0.01 i, u = (2, 2 i, 0), c = 0.4."""
    k = np.arange(nz)[:, None, None]
    i = np.arange(nx)[None, None, :]
    void_fraction = (0.5 + 0.1 * k + 0.01 * i) * np.ones((nz, ny, nx))
    velocity = np.zeros((nz, ny, nx, 3))
    velocity[..., 0] = (k + 1) * np.ones((nz, ny, nx))
    velocity[..., 1] = i * (k + 1) * np.ones((nz, ny, nx))
    tracer = 0.2 * (k + 1) * np.ones((nz, ny, nx))
    return void_fraction, velocity, tracer


def run_command(*argv):
    """(exit code, standard output, standard error) of `freeboard-analysis ARGV...`."""
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        try:
            code = main([str(argument) for argument in argv])
        except SystemExit as exit_:   # argparse: --help and usage errors
            code = exit_.code
    return code, out.getvalue(), err.getvalue()
