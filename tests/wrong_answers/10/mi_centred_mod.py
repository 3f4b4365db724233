EXERCISE = "10.minimum_image"
FAILS = ["same_point_whole_boxes"]
CAUSE = 'whole number of box lengths'

import numpy as np  # noqa: E402


def minimum_image(d, length, periodic):
    """Wrong: np.mod(d, L) - L/2: inside the half box, but shifted by half a box, another point."""
    d = np.array(d, dtype=float)
    L = np.asarray(length, dtype=float)
    per = np.asarray(periodic, dtype=bool)
    d[:, per] = np.mod(d[:, per], L[per]) - L[per] / 2
    return d
