EXERCISE = "10.missed_contact"
FAILS = ["wrong_rule_keeps_the_list"]
CAUSE = 'at most the threshold'

import numpy as np  # noqa: E402


def missed_contact(a, skin, threshold):
    """Wrong: each particle moves 0.75 s whatever the threshold: above a threshold of 0.52 s the
    wrong rule rebuilds too."""
    a = np.asarray(a, dtype=float)
    reach = a[0] + a[1] + skin
    step = 0.75 * skin
    x_ref = np.array([[0.0, 0.0, 0.0], [reach, 0.0, 0.0]])
    x_now = x_ref + np.array([[step, 0.0, 0.0], [-step, 0.0, 0.0]])
    return x_ref, x_now
