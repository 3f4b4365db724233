EXERCISE = "06.dissipated_energy"
FAILS = ["triangle_loop", "elastic_path"]
CAUSE = '\\|d delta\\|'

import numpy as np  # noqa: E402


def dissipated_energy(delta, f):
    """Wrong: |d delta| instead of d delta, adding the areas under loading and unloading."""
    d = np.asarray(delta, dtype=float)
    f = np.asarray(f, dtype=float)
    return float(np.sum(0.5 * (f[1:] + f[:-1]) * np.abs(np.diff(d))))
