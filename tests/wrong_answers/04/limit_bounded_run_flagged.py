EXERCISE = "04.stability_limit"
FAILS = ["symplectic_limit"]
CAUSE = {"symplectic_limit": r"your test calls a bounded run growing"}

import numpy as np  # noqa: E402

from dem_edu import integrate as ig  # noqa: E402


def stability_limit(method):
    """Wrong: calls a run unstable as soon as |x| passes its start x0 = 1, which a bounded
    semi-implicit Euler or leapfrog oscillation does long before its limit."""
    step = ig.step_function(method)

    def accel(x, v, t):
        return -x

    def grows(h, n=400):
        x, v = np.array(1.0), np.array(0.0)
        a = accel(x, v, 0.0)
        with np.errstate(over="ignore", invalid="ignore"):
            for _ in range(n):
                x, v, a = step(x, v, a, accel, 0.0, h)
                if not abs(x) <= 1.0:
                    return True
        return False

    lo, hi = 0.0, 4.0
    while hi - lo > 1e-5:
        mid = 0.5 * (lo + hi)
        lo, hi = (lo, mid) if grows(mid) else (mid, hi)
    return float(hi)
