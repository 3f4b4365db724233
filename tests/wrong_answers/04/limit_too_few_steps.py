EXERCISE = "04.stability_limit"
FAILS = ["rk4_limit"]
CAUSE = {"rk4_limit": r"your runs are too short"}

import numpy as np  # noqa: E402

from dem_edu import integrate as ig  # noqa: E402


def stability_limit(method):
    """Wrong: ten steps per run, and 'grows' only when |x| reaches ten times its start, so a
    slow growth just above the limit goes unseen."""
    step = ig.step_function(method)

    def accel(x, v, t):
        return -x

    def grows(h, n=10):
        x, v = np.array(1.0), np.array(0.0)
        a = accel(x, v, 0.0)
        for _ in range(n):
            x, v, a = step(x, v, a, accel, 0.0, h)
        return not abs(x) < 10.0

    lo, hi = 0.0, 4.0
    while hi - lo > 1e-5:
        mid = 0.5 * (lo + hi)
        lo, hi = (lo, mid) if grows(mid) else (mid, hi)
    return float(hi)
