EXERCISE = "10.missed_contact"
FAILS = ["touching_now"]
CAUSE = 'two displacements'

import numpy as np  # noqa: E402


def missed_contact(a, skin, threshold):
    """Wrong: only one particle moves, by the whole threshold: the gap closes by at most s."""
    a = np.asarray(a, dtype=float)
    reach = a[0] + a[1] + skin
    x_ref = np.array([[0.0, 0.0, 0.0], [reach, 0.0, 0.0]])
    x_now = x_ref + np.array([[0.0, 0.0, 0.0], [-threshold, 0.0, 0.0]])
    return x_ref, x_now
