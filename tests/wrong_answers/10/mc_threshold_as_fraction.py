EXERCISE = "10.missed_contact"
FAILS = ["touching_now", "s_half_rule_rebuilds"]
CAUSE = {'s_half_rule_rebuilds': 'no particle moved more than s/2'}

import numpy as np  # noqa: E402


def missed_contact(a, skin, threshold):
    """Wrong: the threshold read as a fraction of the skin (threshold * skin): the particles
    hardly move."""
    a = np.asarray(a, dtype=float)
    reach = a[0] + a[1] + skin
    step = 0.5 * (0.5 + threshold) * skin * threshold
    x_ref = np.array([[0.0, 0.0, 0.0], [reach, 0.0, 0.0]])
    x_now = x_ref + np.array([[step, 0.0, 0.0], [-step, 0.0, 0.0]])
    return x_ref, x_now
