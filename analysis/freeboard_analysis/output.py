"""Pictures and tables written the way Freeboard writes its files: to a temporary name, then renamed, so a
killed command never leaves a half-written PNG or CSV under the final name. An output path whose folder
does not exist is an InputError naming it."""
import os

import numpy as np

from freeboard_analysis.errors import InputError


def check_folder(path):
    """An InputError when the folder that is to hold `path` does not exist."""
    folder = os.path.dirname(path) or "."
    if not os.path.isdir(folder):
        raise InputError(f"{path}: cannot write it, no such folder {folder}")


def save_figure(figure, path, dpi=120):
    """Saves a matplotlib figure as PNG at `path`."""
    check_folder(path)
    temporary = path + ".tmp.png"
    figure.savefig(temporary, dpi=dpi, bbox_inches="tight")
    os.replace(temporary, path)


def save_csv(path, table, header):
    """Writes the rows of `table` as CSV with the comma-separated `header` line."""
    check_folder(path)
    temporary = path + ".tmp"
    np.savetxt(temporary, table, delimiter=",", header=header, comments="", fmt="%.9g")
    os.replace(temporary, path)


def save_text(path, text):
    """Writes `text` to `path`."""
    check_folder(path)
    temporary = path + ".tmp"
    with open(temporary, "w") as file:
        file.write(text)
    os.replace(temporary, path)


def pyplot():
    """matplotlib.pyplot on the Agg backend (files only, no display), imported on first use so that
    --help and bad input answer without loading it."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt
