EXERCISE = "10.minimum_image"
FAILS = ["inputs_unchanged"]
CAUSE = {"inputs_unchanged": "\\bd\\b"}

import numpy as np  # noqa: E402


def minimum_image(d, length, periodic):
    """Wrong (against the rule, right in its values): shifts the caller's array in place."""
    L = np.asarray(length, dtype=float)
    per = np.asarray(periodic, dtype=bool)
    d[:, per] -= L[per] * np.rint(d[:, per] / L[per])
    return d
