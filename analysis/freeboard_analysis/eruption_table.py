"""Reading the eruption table that `freeboard analyse eruptions` and `freeboard pool eruptions` write
(from-snapshots/eruptions.csv, pooled/eruptions.csv; columns in docs/eruption-patterns.md) for the
commands and studies that read it, with one check of its columns and numbers, so that bad input is one
InputError naming the file, the column and the eruption."""
import csv
import math
import os

from freeboard_analysis.csv_tables import csv_header
from freeboard_analysis.errors import InputError


def read_eruption_table(path, needed, require_rows=True):
    """The rows of an eruption table as dicts of strings, after checking that it has the columns
    `needed` (and, with require_rows, at least one eruption)."""
    if not os.path.isfile(path):
        raise InputError(f"{path}: no such eruption table")
    csv_header(path, (), "an eruption table (eruptions.csv)")
    with open(path, newline="") as file:
        reader = csv.DictReader(file)
        header = reader.fieldnames or []
        rows = list(reader)
    missing = [name for name in needed if name not in header]
    if missing:
        raise InputError(f"{path}: missing column(s) {', '.join(missing)} (the table has {', '.join(header) or 'none'})")
    if require_rows and not rows:
        raise InputError(f"{path}: no eruptions in the table")
    return rows


def number(row, name, path):
    """The value of column `name` of `row` as a float (NaN for an empty cell)."""
    text = row[name].strip()
    try:
        return float(text) if text else math.nan
    except ValueError:
        raise InputError(f"{path}: column {name} of eruption {row['eruption']}: '{text}' is not a number") from None
