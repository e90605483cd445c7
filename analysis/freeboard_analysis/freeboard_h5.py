"""The one Python reader of Freeboard's HDF5 layout (documented in src/io/README.md).

Every reader checks what it opens: a missing file, a file that is not HDF5 (a CSV given for a snapshot),
a missing group (a snapshot without /gas given to a gas plot) or dataset is an InputError that names
the file and the part, so that a command reports bad input in one line instead of a traceback."""
import contextlib
import os
import tomllib

import h5py
import numpy as np

from freeboard_analysis.errors import InputError

GROUP_MEANING = {
    "particles": "a particle snapshot (particles_NNNNNN.h5 or final.h5)",
    "gas": "a snapshot or gas frame of a coupled run",
    "averages": "the time averages of a run (averages.h5)",
    "vortices": "the vortex tables of `freeboard analyse vortices` (vortices.h5)",
    "run": "a file written by `freeboard run`",
    "checkpoint": "a checkpoint (checkpoint.h5)",
}


@contextlib.contextmanager
def open_file(path):
    """The HDF5 file at `path`, open for reading; an InputError for a missing file or one that is not HDF5."""
    if not os.path.isfile(path):
        raise InputError(f"{path}: no such file")
    if not h5py.is_hdf5(path):
        raise InputError(f"{path}: not an HDF5 file (expected a file that Freeboard writes)")
    with h5py.File(path, "r") as file:
        yield file


def group_of(file, name):
    """The group /name of an open file; an InputError naming what kind of file has it when it is missing."""
    if name not in file or not isinstance(file[name], h5py.Group):
        kind = GROUP_MEANING.get(name.split("/")[0], "a Freeboard file")
        raise InputError(f"{file.filename}: no group /{name} (expected {kind})")
    return file[name]


def read_datasets(group, names):
    """Dict name -> numpy array of the datasets `names` of `group`; an InputError for a missing one."""
    data = {}
    for name in names:
        if name not in group:
            raise InputError(f"{group.file.filename}: no dataset {group.name}/{name}")
        data[name] = np.asarray(group[name])
    return data


def attribute(group, name):
    """The attribute `name` of `group`; an InputError when it is missing."""
    if name not in group.attrs:
        raise InputError(f"{group.file.filename}: no attribute '{name}' on {group.name}")
    return group.attrs[name]


def read_particles(path):
    """Particle snapshot: dict of numpy arrays (id, species, radius, position, velocity,
    angular_velocity) plus 'time' [s] and 'step'."""
    with open_file(path) as f:
        group = group_of(f, "particles")
        data = read_datasets(group, ("id", "species", "radius", "position", "velocity", "angular_velocity"))
        data["time"] = float(attribute(group, "time"))
        data["step"] = int(attribute(group, "step"))
    return data


def has_gas(path):
    """True when the snapshot holds the gas fields of a coupled run (/gas)."""
    with open_file(path) as f:
        return "gas" in f


def read_gas_time(path):
    """The time [s] of a snapshot's or gas frame's gas fields (/gas), without reading the fields."""
    with open_file(path) as f:
        return float(attribute(group_of(f, "gas"), "time"))


def read_checkpoint_counters(path):
    """The named counters of a run's checkpoint (/checkpoint/counters: gas_frames, snapshots, ...), as a
    dict of ints."""
    with open_file(path) as f:
        counters = read_datasets(group_of(f, "checkpoint/counters"), ("name", "value"))
        return {name.decode(): int(value) for name, value in zip(counters["name"], counters["value"])}


def cell_centres(data):
    """Adds 'x' and 'y', the cell-centre coordinates [m] along x and y, to a dict with cells, origin, spacing."""
    for axis, name in enumerate("xy"):
        data[name] = data["origin"][axis] + (np.arange(data["cells"][axis]) + 0.5) * data["spacing"][axis]
    return data


def read_gas(path):
    """Gas fields of a snapshot: dict with 'time' [s], 'cells' (nx, ny, nz), 'origin' and 'spacing' [m],
    the cell fields void_fraction, pressure, density as (nz, ny, nx) arrays, interstitial_velocity and
    superficial_velocity as (nz, ny, nx, 3), velocity_x/_y/_z on their faces, 'x', 'y' the cell-centre
    coordinates [m] along x and y, and, in gas frames that have it, particle_velocity (nz, ny, nx, 3; NaN
    where no particle lies)."""
    with open_file(path) as f:
        group = group_of(f, "gas")
        data = read_datasets(group, ("cells", "origin", "spacing", "void_fraction", "pressure", "density",
                                     "velocity_x", "velocity_y", "velocity_z", "interstitial_velocity",
                                     "superficial_velocity"))
        if "particle_velocity" in group:
            data["particle_velocity"] = np.asarray(group["particle_velocity"])
        data["time"] = float(attribute(group, "time"))
    return cell_centres(data)


def read_case(path):
    """The resolved case of the run that wrote the file (/run/case_text) as a dict of TOML tables."""
    with open_file(path) as f:
        text = read_datasets(group_of(f, "run"), ("case_text",))["case_text"][()]
    text = text.decode() if isinstance(text, bytes) else str(text)
    try:
        return tomllib.loads(text)
    except tomllib.TOMLDecodeError as error:
        raise InputError(f"{path}: /run/case_text is not a TOML case ({error})") from None


def read_tracers(path):
    """Tracer mass fractions of a snapshot: dict name -> (nz, ny, nx) array, in case order (empty
    without tracers)."""
    with open_file(path) as f:
        group = group_of(f, "gas")
        if "tracer_names" not in group:
            return {}
        names = [name.decode() if isinstance(name, bytes) else str(name) for name in group["tracer_names"][()]]
        fields = read_datasets(group, ["tracer_" + name for name in names])
    return {name: fields["tracer_" + name] for name in names}


def read_averages(path):
    """Time averages (averages.h5): dict with start_time, sampled_time, n_samples, first/last_sample_time,
    cells, origin, spacing, 'x', 'y' cell centres, void_fraction (nz, ny, nx) and interstitial_velocity,
    superficial_velocity, particle_velocity (nz, ny, nx, 3; NaN where no particle was)."""
    with open_file(path) as f:
        group = group_of(f, "averages")
        data = read_datasets(group, ("cells", "origin", "spacing", "void_fraction", "interstitial_velocity",
                                     "superficial_velocity", "particle_velocity"))
        for name in ("start_time", "sampled_time", "first_sample_time", "last_sample_time"):
            data[name] = float(attribute(group, name))
        data["n_samples"] = int(attribute(group, "n_samples"))
    return cell_centres(data)


def read_vortices(path):
    """Vortex tables of `freeboard analyse vortices` (from-snapshots/vortices.h5): dict with 'parameters'
    (the attributes of /vortices) and 'cores', 'tracks', 'pairs', each a dict of column arrays named as in
    the CSV files (src/io/README.md)."""
    with open_file(path) as f:
        group = group_of(f, "vortices")
        data = {"parameters": {name: (value.decode() if isinstance(value, bytes) else value)
                               for name, value in group.attrs.items()}}
        for table in ("cores", "tracks", "pairs"):
            columns = group_of(f, f"vortices/{table}")
            data[table] = read_datasets(columns, list(columns))
    return data
