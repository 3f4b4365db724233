EXERCISE = "03.ftcs_step"
FAILS = ["seed_table", "sine_mode_factor", "dirichlet_ends", "heat_balance"]
CAUSE = r"NaN or inf"

import numpy as np  # noqa: E402


def ftcs_step(T, alpha):
    """Wrong: uses the package's second difference instead of writing the stencil (alpha
    already holds dx^2, so h = 1; right if it ran: it is hidden while grading); when that is
    refused, returns NaN, so every lost point is due to the hiding."""
    from dem_edu.fd import central_second_difference

    T = np.asarray(T, dtype=float)
    new = T.copy()
    try:
        new[1:-1] = T[1:-1] + alpha * central_second_difference(T, 1.0)
    except Exception:
        new[:] = np.nan
    return new
