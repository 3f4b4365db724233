EXERCISE = "10.predict_cell_tests"
FAILS = ["estimate"]
CAUSE = "each distance test serves two particles"

import math  # noqa: E402


def predict_cell_tests():
    """Wrong: 3^3 rho h^3, every particle's meetings counted as its own tests."""
    lo, hi = 0.8e-3, 1.2e-3
    rho = 0.4 / (4 / 3 * math.pi * (hi**4 - lo**4) / (4 * (hi - lo)))
    return 27 * rho * (2 * hi + 1e-4) ** 3
