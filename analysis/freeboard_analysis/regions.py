"""Connected regions of a cell mask in one (ny, nx) plane, 4-neighbour connectivity (the rule of
src/diagnostics/bubbles.hpp): the bubbles, domes and tracer blobs of the eruption pictures."""
from collections import deque

import numpy as np


def regions(mask):
    """Labels of the 4-connected regions of `mask` (ny, nx), numbered 1.. in the order their first cell
    comes in row-major order, 0 outside; and their count."""
    labels = np.zeros(mask.shape, dtype=int)
    count = 0
    for start in zip(*np.nonzero(mask)):
        if labels[start]:
            continue
        count += 1
        labels[start] = count
        queue = deque([start])
        while queue:
            j, i = queue.popleft()
            for dj, di in ((1, 0), (-1, 0), (0, 1), (0, -1)):
                n = (j + dj, i + di)
                if 0 <= n[0] < mask.shape[0] and 0 <= n[1] < mask.shape[1] and mask[n] and not labels[n]:
                    labels[n] = count
                    queue.append(n)
    return labels, count
