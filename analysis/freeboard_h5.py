"""The one Python reader of Freeboard's HDF5 layout (documented in src/io/README.md)."""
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
