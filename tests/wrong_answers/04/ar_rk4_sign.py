"""Closed forms, with a sign slip in RK4's: sqrt(1 + h^6/72 + h^8/576)."""
import math

EXERCISE = "04.amplification_radius"
FAILS = ["rk4"]
CAUSE = {"rk4": r"R\(z\) = 1 \+ z \+ z\^2/2"}


def amplification_radius(method, omega0_dt):
    h = float(omega0_dt)
    if method == "forward_euler":
        return math.sqrt(1.0 + h**2)
    if method in ("semi_implicit_euler", "leapfrog", "velocity_verlet"):
        if h <= 2.0:
            return 1.0
        c = (h**2 - 2.0) / 2.0
        return c + math.sqrt(c**2 - 1.0)
    if method == "rk4":
        return math.sqrt(1.0 + h**6 / 72 + h**8 / 576)
    raise ValueError(f"method = {method!r} is not allowed")
