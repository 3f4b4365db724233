EXERCISE = "10.minimum_image"
FAILS = ["same_point_whole_boxes"]
CAUSE = 'whole number of box lengths'

import numpy as np  # noqa: E402


def minimum_image(d, length, periodic):
    """Wrong: whole half boxes taken away, rint(d / (L/2)): a shift by L/2 is not an image."""
    d = np.array(d, dtype=float)
    L = np.asarray(length, dtype=float)
    per = np.asarray(periodic, dtype=bool)
    half = L[per] / 2
    d[:, per] -= half * np.rint(d[:, per] / half)
    return d
