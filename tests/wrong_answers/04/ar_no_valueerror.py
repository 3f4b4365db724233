"""An unknown name silently falls through to forward Euler instead of raising ValueError."""
import numpy as np

EXERCISE = "04.amplification_radius"
FAILS = ["unknown_method"]
CAUSE = {"unknown_method": r"must raise ValueError"}


def amplification_radius(method, omega0_dt):
    h = float(omega0_dt)
    if method in ("semi_implicit_euler", "leapfrog"):
        G = np.array([[1.0 - h**2, h], [-h, 1.0]])
    elif method == "velocity_verlet":
        G = np.array([[1.0 - h**2 / 2, h], [-h * (1.0 - h**2 / 4), 1.0 - h**2 / 2]])
    elif method == "rk4":
        Z = h * np.array([[0.0, 1.0], [-1.0, 0.0]])
        G = np.eye(2) + Z + Z @ Z / 2 + Z @ Z @ Z / 6 + Z @ Z @ Z @ Z / 24
    else:
        G = np.array([[1.0, h], [-h, 1.0]])
    return float(np.max(np.abs(np.linalg.eigvals(G))))
