EXERCISE = "07.project_spring"
FAILS = ["in_tangent_plane"]
CAUSE = 'summed over all contacts'

import numpy as np  # noqa: E402


def project_spring(xi, n):
    """Wrong: n . xi summed over all contacts (one number) instead of per row."""
    xi, n = np.asarray(xi, dtype=float), np.asarray(n, dtype=float)
    return xi - n * np.sum(n * xi)
