"""Velocity Verlet's matrix with G21 = -h (1 + h^2/4): det G = 1 + h^4/2, no longer 1."""
import numpy as np

EXERCISE = "04.amplification_radius"
FAILS = ["symplectic_stable", "symplectic_beyond_limit"]
CAUSE = {"symplectic_stable": r"det G = 1"}


def amplification_radius(method, omega0_dt):
    h = float(omega0_dt)
    if method == "forward_euler":
        G = np.array([[1.0, h], [-h, 1.0]])
    elif method in ("semi_implicit_euler", "leapfrog"):
        G = np.array([[1.0 - h**2, h], [-h, 1.0]])
    elif method == "velocity_verlet":
        G = np.array([[1.0 - h**2 / 2, h], [-h * (1.0 + h**2 / 4), 1.0 - h**2 / 2]])
    elif method == "rk4":
        Z = h * np.array([[0.0, 1.0], [-1.0, 0.0]])
        G = np.eye(2) + Z + Z @ Z / 2 + Z @ Z @ Z / 6 + Z @ Z @ Z @ Z / 24
    else:
        raise ValueError(f"method = {method!r} is not allowed")
    return float(np.max(np.abs(np.linalg.eigvals(G))))
