EXERCISE = "10.minimum_image"
FAILS = ["within_half_a_box"]
CAUSE = {'within_half_a_box': 'truncation'}

import numpy as np  # noqa: E402


def minimum_image(d, length, periodic):
    """Wrong: whole boxes removed towards zero (np.trunc, like fmod): the remainder lies in (-L,
    L)."""
    d = np.array(d, dtype=float)
    L = np.asarray(length, dtype=float)
    per = np.asarray(periodic, dtype=bool)
    d[:, per] -= L[per] * np.trunc(d[:, per] / L[per])
    return d
