EXERCISE = "10.missed_contact"
FAILS = ["touching_now"]
CAUSE = 'two displacements'

import numpy as np  # noqa: E402


def missed_contact(a, skin, threshold):
    """Wrong: the two particles move apart sideways (perpendicular to the line of centres): the
    gap grows."""
    a = np.asarray(a, dtype=float)
    reach = a[0] + a[1] + skin
    step = 0.5 * (0.5 * skin + threshold)
    x_ref = np.array([[0.0, 0.0, 0.0], [reach, 0.0, 0.0]])
    x_now = x_ref + np.array([[0.0, step, 0.0], [0.0, -step, 0.0]])
    return x_ref, x_now
