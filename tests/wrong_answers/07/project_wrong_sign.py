EXERCISE = "07.project_spring"
FAILS = ["in_tangent_plane", "turned_normal"]
CAUSE = 'added the normal part'

import numpy as np  # noqa: E402


def project_spring(xi, n):
    """Wrong: the normal part added instead of removed, xi + n (n . xi)."""
    xi, n = np.asarray(xi, dtype=float), np.asarray(n, dtype=float)
    return xi + n * np.sum(n * xi, axis=1, keepdims=True)
