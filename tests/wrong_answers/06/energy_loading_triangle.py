EXERCISE = "06.dissipated_energy"
FAILS = ["triangle_loop", "elastic_path"]
CAUSE = 'stored at the peak'

import numpy as np  # noqa: E402


def dissipated_energy(delta, f):
    """Wrong: the stored loading energy 1/2 f_max delta_max, not the loop's area."""
    return float(0.5 * np.max(f) * np.max(delta))
