EXERCISE = "06.dissipated_energy"
FAILS = ["triangle_loop", "adhesive_loop"]
CAUSE = 'the sign'

import numpy as np  # noqa: E402


def dissipated_energy(delta, f):
    """Wrong: integrates delta df (the axes swapped), which around a loop is minus the area."""
    d = np.asarray(delta, dtype=float)
    f = np.asarray(f, dtype=float)
    return float(np.sum(0.5 * (d[1:] + d[:-1]) * np.diff(f)))
