"""Pictures and tables written the way Freeboard writes its files: to a temporary name, then renamed, so a
killed script never leaves a half-written PNG or CSV under the final name."""
import os

import numpy as np


def save_figure(figure, path, dpi=120):
    """Saves a matplotlib figure as PNG at `path`."""
    temporary = path + ".tmp.png"
    figure.savefig(temporary, dpi=dpi, bbox_inches="tight")
    os.replace(temporary, path)


def save_csv(path, table, header):
    """Writes the rows of `table` as CSV with the comma-separated `header` line."""
    temporary = path + ".tmp"
    np.savetxt(temporary, table, delimiter=",", header=header, comments="", fmt="%.9g")
    os.replace(temporary, path)


def save_text(path, text):
    """Writes `text` to `path`."""
    temporary = path + ".tmp"
    with open(temporary, "w") as file:
        file.write(text)
    os.replace(temporary, path)
