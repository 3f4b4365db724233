EXERCISE = "10.missed_contact"
FAILS = ["not_listed_at_build"]
CAUSE = 'in the list'

import numpy as np  # noqa: E402


def missed_contact(a, skin, threshold):
    """Wrong: the pair starts inside the skin (gap s/2): it is in the list, nothing is missed."""
    a = np.asarray(a, dtype=float)
    reach = a[0] + a[1] + 0.5 * skin
    step = 0.5 * (0.5 * skin + threshold)
    x_ref = np.array([[0.0, 0.0, 0.0], [reach, 0.0, 0.0]])
    x_now = x_ref + np.array([[step, 0.0, 0.0], [-step, 0.0, 0.0]])
    return x_ref, x_now
