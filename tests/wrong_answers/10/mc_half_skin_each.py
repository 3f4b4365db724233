EXERCISE = "10.missed_contact"
FAILS = ["touching_now", "s_half_rule_rebuilds"]
CAUSE = {'touching_now': 'overlap\\s+must be > 0'}

import numpy as np  # noqa: E402


def missed_contact(a, skin, threshold):
    """Wrong: each particle moves exactly s/2: the gap closes to exactly 0, which is not a
    contact."""
    a = np.asarray(a, dtype=float)
    reach = a[0] + a[1] + skin
    step = 0.5 * skin
    x_ref = np.array([[0.0, 0.0, 0.0], [reach, 0.0, 0.0]])
    x_now = x_ref + np.array([[step, 0.0, 0.0], [-step, 0.0, 0.0]])
    return x_ref, x_now
