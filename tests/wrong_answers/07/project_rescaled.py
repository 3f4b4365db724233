EXERCISE = "07.project_spring"
FAILS = ["only_normal_part_removed", "turned_normal"]
CAUSE = {'only_normal_part_removed': 'rescale'}

import numpy as np  # noqa: E402


def project_spring(xi, n):
    """Wrong for this contract (the seed's plain projection): rescaled back to |xi'|."""
    xi, n = np.asarray(xi, dtype=float), np.asarray(n, dtype=float)
    p = xi - n * np.sum(n * xi, axis=1, keepdims=True)
    return p * (np.linalg.norm(xi, axis=1) / np.linalg.norm(p, axis=1))[:, None]
