EXERCISE = "10.minimum_image"
FAILS = ["within_half_a_box"]
CAUSE = {'within_half_a_box': 'np.floor'}

import numpy as np  # noqa: E402


def minimum_image(d, length, periodic):
    """Wrong: the remainder in [0, L) (np.floor), not the nearest image."""
    d = np.array(d, dtype=float)
    L = np.asarray(length, dtype=float)
    per = np.asarray(periodic, dtype=bool)
    d[:, per] -= L[per] * np.floor(d[:, per] / L[per])
    return d
