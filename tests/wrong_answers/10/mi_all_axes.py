EXERCISE = "10.minimum_image"
FAILS = ["non_periodic_axes_untouched"]
CAUSE = 'only periodic axes'

import numpy as np  # noqa: E402


def minimum_image(d, length, periodic):
    """Wrong: the minimum image taken on every axis, periodic or not."""
    d = np.array(d, dtype=float)
    L = np.asarray(length, dtype=float)
    d -= L * np.rint(d / L)
    return d
