EXERCISE = "03.growth_threshold"
FAILS = ["seed_grid", "other_grids"]
CAUSE = r"von Neumann's 1/2"

import numpy as np  # noqa: E402


def growth_threshold(nx):
    """Wrong: calls a run 'growing' as soon as it undershoots the end temperature (the maximum
    principle failing), which happens at every alpha > 1/2 in the first step."""
    T0 = np.zeros(nx)
    T0[nx // 2] = 1.0

    def breaks(alpha):
        T = T0.copy()
        for _ in range(50):
            T[1:-1] = T[1:-1] + alpha * (T[2:] - 2 * T[1:-1] + T[:-2])
            if T.min() < -1e-12:
                return True
        return False

    lo, hi = 0.4, 0.6
    while hi - lo > 1e-6:
        mid = 0.5 * (lo + hi)
        lo, hi = (lo, mid) if breaks(mid) else (mid, hi)
    return float(hi)
