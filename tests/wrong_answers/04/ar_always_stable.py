"""'Symplectic methods conserve energy, so rho = 1': forgets the limit h = 2."""
import math

EXERCISE = "04.amplification_radius"
FAILS = ["symplectic_beyond_limit"]
CAUSE = {"symplectic_beyond_limit": r"modulus of the larger real eigenvalue"}


def amplification_radius(method, omega0_dt):
    h = float(omega0_dt)
    if method == "forward_euler":
        return math.sqrt(1.0 + h**2)
    if method in ("semi_implicit_euler", "leapfrog", "velocity_verlet"):
        return 1.0
    if method == "rk4":
        return math.sqrt(1.0 - h**6 / 72 + h**8 / 576)
    raise ValueError(f"method = {method!r} is not allowed")
