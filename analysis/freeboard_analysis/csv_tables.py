"""Checks on the CSV tables that Freeboard writes (bubbles.csv, bed_surface.csv, vortex_cores.csv, ...)
before a command reads them: the file exists, is text (not an HDF5 file given in its place) and has the
columns the command reads; otherwise an InputError names the file and what is missing."""
import os

from freeboard_analysis.errors import InputError


def csv_header(path, needed, kind):
    """The column names of the CSV table at `path` (its first line), after checking that it has
    `needed`; `kind` says what table is expected, for the message."""
    if not os.path.isfile(path):
        raise InputError(f"{path}: no such file (expected {kind})")
    try:
        with open(path, encoding="utf-8") as file:
            first = file.readline()
    except UnicodeDecodeError:
        raise InputError(f"{path}: not a CSV text file (expected {kind})") from None
    header = first.strip().split(",") if first.strip() else []
    missing = [name for name in needed if name not in header]
    if missing:
        raise InputError(f"{path}: missing column(s) {', '.join(missing)} (expected {kind}; "
                         f"the file's first line has {', '.join(header) or 'nothing'})")
    return header
