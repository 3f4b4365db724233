EXERCISE = "06.dissipated_energy"
FAILS = ["triangle_loop", "adhesive_loop", "open_loading"]
CAUSE = {"triangle_loop": "factor 2", "open_loading": "factor 2"}

import numpy as np  # noqa: E402


def dissipated_energy(delta, f):
    """Wrong: the trapezoid's 1/2 dropped, sum (f_k + f_k+1)(d_k+1 - d_k)."""
    d = np.asarray(delta, dtype=float)
    f = np.asarray(f, dtype=float)
    return float(np.sum((f[1:] + f[:-1]) * np.diff(d)))
