EXERCISE = "10.minimum_image"
FAILS = ["far_images", "within_half_a_box"]
CAUSE = {'far_images': 'many boxes away'}

import numpy as np  # noqa: E402


def minimum_image(d, length, periodic):
    """Wrong: one box length added or taken away at most: images farther than one box stay far."""
    d = np.array(d, dtype=float)
    L = np.asarray(length, dtype=float)
    per = np.asarray(periodic, dtype=bool)
    for k in np.flatnonzero(per):
        col = d[:, k]
        d[:, k] = np.where(col > L[k] / 2, col - L[k], np.where(col < -L[k] / 2, col + L[k], col))
    return d
