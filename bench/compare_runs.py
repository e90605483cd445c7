"""Whether two runs' HDF5 files hold bitwise the same data: every dataset of FILE_A and FILE_B compared
bit for bit, element by element (so 0.0 and -0.0 differ, and a NaN equals the same NaN), attributes ignored (they carry provenance and wall times).
Used to show that a change of the binary leaves a run's numbers untouched (docs/performance.md).
Usage: /usr/bin/python3 bench/compare_runs.py FILE_A FILE_B
Prints datasets=N differing=M and, for each differing dataset, its name and the count of differing
elements; exit code 0 when nothing differs, 1 otherwise."""
import sys

import h5py
import numpy as np


def datasets(group, prefix=""):
    found = {}
    for name, item in group.items():
        path = f"{prefix}/{name}"
        if isinstance(item, h5py.Dataset):
            found[path] = item[()]
        else:
            found.update(datasets(item, path))
    return found


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    with h5py.File(sys.argv[1], "r") as a, h5py.File(sys.argv[2], "r") as b:
        first, second = datasets(a), datasets(b)
    differing = 0
    for path in sorted(set(first) | set(second)):
        if path not in first or path not in second:
            print(f"only_in_one={path}")
            differing += 1
            continue
        x, y = np.asarray(first[path]), np.asarray(second[path])
        if x.shape != y.shape:
            print(f"shape_differs={path}")
            differing += 1
            continue
        if x.dtype.kind in "fciub" and x.dtype == y.dtype:
            # The bits of each element, as unsigned integers of its size.
            bits = np.dtype(f"u{x.dtype.itemsize}") if x.dtype.kind != "c" else np.dtype(f"u{x.dtype.itemsize // 2}")
            unequal = np.ascontiguousarray(x).view(bits) != np.ascontiguousarray(y).view(bits)
        else:
            unequal = np.asarray(x != y)
        if np.any(unequal):
            print(f"differs={path} elements={int(np.count_nonzero(unequal))}")
            differing += 1
    print(f"datasets={len(set(first) | set(second))}")
    print(f"differing={differing}")
    sys.exit(1 if differing else 0)


main()
