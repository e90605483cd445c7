"""The one Python reader of Freeboard's HDF5 layout (documented in src/io/README.md)."""
import tomllib

import h5py
import numpy as np


def read_particles(path):
    """Particle snapshot: dict of numpy arrays (id, species, radius, position, velocity,
    angular_velocity) plus 'time' [s] and 'step'."""
    with h5py.File(path, "r") as f:
        group = f["particles"]
        data = {name: np.asarray(group[name]) for name in
                ("id", "species", "radius", "position", "velocity", "angular_velocity")}
        data["time"] = float(group.attrs["time"])
        data["step"] = int(group.attrs["step"])
    return data


def has_gas(path):
    """True when the snapshot holds the gas fields of a coupled run (/gas)."""
    with h5py.File(path, "r") as f:
        return "gas" in f


def read_gas_time(path):
    """The time [s] of a snapshot's or gas frame's gas fields (/gas), without reading the fields."""
    with h5py.File(path, "r") as f:
        return float(f["gas"].attrs["time"])


def read_checkpoint_counters(path):
    """The named counters of a run's checkpoint (/checkpoint/counters: gas_frames, snapshots, ...), as a
    dict of ints."""
    with h5py.File(path, "r") as f:
        counters = f["checkpoint/counters"]
        return {name.decode(): int(value) for name, value in zip(counters["name"][()], counters["value"][()])}


def read_gas(path):
    """Gas fields of a snapshot: dict with 'time' [s], 'cells' (nx, ny, nz), 'origin' and 'spacing' [m],
    the cell fields void_fraction, pressure, density as (nz, ny, nx) arrays, interstitial_velocity and
    superficial_velocity as (nz, ny, nx, 3), velocity_x/_y/_z on their faces, 'x', 'y' the cell-centre
    coordinates [m] along x and y, and, in gas frames that have it, particle_velocity (nz, ny, nx, 3; NaN
    where no particle lies)."""
    with h5py.File(path, "r") as f:
        group = f["gas"]
        data = {name: np.asarray(group[name]) for name in
                ("cells", "origin", "spacing", "void_fraction", "pressure", "density", "velocity_x",
                 "velocity_y", "velocity_z", "interstitial_velocity", "superficial_velocity")}
        if "particle_velocity" in group:
            data["particle_velocity"] = np.asarray(group["particle_velocity"])
        data["time"] = float(group.attrs["time"])
    for axis, name in enumerate("xy"):
        data[name] = data["origin"][axis] + (np.arange(data["cells"][axis]) + 0.5) * data["spacing"][axis]
    return data


def read_case(path):
    """The resolved case of the run that wrote the file (/run/case_text) as a dict of TOML tables."""
    with h5py.File(path, "r") as f:
        text = f["run"]["case_text"][()]
    return tomllib.loads(text.decode() if isinstance(text, bytes) else text)


def read_tracers(path):
    """Tracer mass fractions of a snapshot: dict name -> (nz, ny, nx) array, in case order (empty
    without tracers)."""
    with h5py.File(path, "r") as f:
        group = f["gas"]
        if "tracer_names" not in group:
            return {}
        names = [name.decode() if isinstance(name, bytes) else str(name) for name in group["tracer_names"][()]]
        return {name: np.asarray(group["tracer_" + name]) for name in names}


def read_averages(path):
    """Time averages (averages.h5): dict with start_time, sampled_time, n_samples, first/last_sample_time,
    cells, origin, spacing, 'x', 'y' cell centres, void_fraction (nz, ny, nx) and interstitial_velocity,
    superficial_velocity, particle_velocity (nz, ny, nx, 3; NaN where no particle was)."""
    with h5py.File(path, "r") as f:
        group = f["averages"]
        data = {name: np.asarray(group[name]) for name in
                ("cells", "origin", "spacing", "void_fraction", "interstitial_velocity", "superficial_velocity",
                 "particle_velocity")}
        for name in ("start_time", "sampled_time", "first_sample_time", "last_sample_time"):
            data[name] = float(group.attrs[name])
        data["n_samples"] = int(group.attrs["n_samples"])
    for axis, name in enumerate("xy"):
        data[name] = data["origin"][axis] + (np.arange(data["cells"][axis]) + 0.5) * data["spacing"][axis]
    return data


def read_vortices(path):
    """Vortex tables of `freeboard analyse vortices` (from-snapshots/vortices.h5): dict with 'parameters'
    (the attributes of /vortices) and 'cores', 'tracks', 'pairs', each a dict of column arrays named as in
    the CSV files (src/io/README.md)."""
    with h5py.File(path, "r") as f:
        group = f["vortices"]
        data = {"parameters": {name: (value.decode() if isinstance(value, bytes) else value)
                               for name, value in group.attrs.items()}}
        for table in ("cores", "tracks", "pairs"):
            data[table] = {name: np.asarray(group[table][name]) for name in group[table]}
    return data
