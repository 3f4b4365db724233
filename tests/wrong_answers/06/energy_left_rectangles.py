EXERCISE = "06.dissipated_energy"
FAILS = ["triangle_loop"]
CAUSE = 'rectangles'

import numpy as np  # noqa: E402


def dissipated_energy(delta, f):
    """Wrong: left rectangles, sum f_k (d_k+1 - d_k): not exact on coarse piecewise-linear data."""
    d = np.asarray(delta, dtype=float)
    f = np.asarray(f, dtype=float)
    return float(np.sum(f[:-1] * np.diff(d)))
